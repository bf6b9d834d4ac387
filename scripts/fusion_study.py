#!/usr/bin/env python3
"""One-off study of the adaptive fusion's choices (src/matting/NOTES-foreground.md, "Noise depth", the
twenty-first session's bullets). numpy + OpenCV (Debian's python3-opencv, /usr/bin/python3).

usage: scripts/fusion_study.py SEQ_ROOT OUT_ROOT
  SEQ_ROOT/actor-N: `tele3d synth --scene actor-N --out SEQ_ROOT/actor-N` (N = 1..7)
  OUT_ROOT/actor-N: `tele3d matte --stages trimap --no-noise-depth --in SEQ_ROOT/actor-N --out ...`

Every 10th frame after the 60 background frames. Approximations (why the figures are a study,
not the evaluation): "near a depth edge" is the 3x3 morphological gradient of the depth mask
dilated by 7x7 (the kernel uses its boundary kernel); the noise-depth rule is re-applied to the
rule-off mask; the colour background is the per-pixel median of the learning frames (the kernel
uses the mixture's top Gaussian). Prints per-video and mean F of each variant, the rule's pixels
by trimap label, the fusion's wrong and right choices where the two masks disagree, and the
far-from-edge colour-only pixels it leaves out (the feet on the floor) by how far their depth lies
ahead of the background's (43.5 px m = fx * baseline of the presets). `rule_far_speckle` (twenty-second
session): colour AND depth near the boundary of depth-mask speckle far from the person."""
import sys
import cv2
import numpy as np

rd = lambda p: cv2.imread(p, cv2.IMREAD_UNCHANGED)


def alpha(p):
    a = rd(p).astype(np.float64)
    a = a[..., 0] if a.ndim == 3 else a
    return a / (65535. if a.max() > 255 else 255.)


def near_of(d):
    du = d.astype(np.uint8)
    edge = cv2.dilate(du, np.ones((3, 3), np.uint8)) != cv2.erode(du, np.ones((3, 3), np.uint8))
    return cv2.dilate(edge.astype(np.uint8), np.ones((7, 7), np.uint8)) > 0


def far_speckle_near(d):
    """"Near" owed only to depth-mask components more than 10 px from every component of at least
    300 px (the person): the speckle at the background's own depth edges (actor-4's chair)."""
    n, lab, st, _ = cv2.connectedComponentsWithStats(d.astype(np.uint8), connectivity=8)
    big = np.isin(lab, np.nonzero(st[:, cv2.CC_STAT_AREA] >= 300)[0]) & d
    closeby = cv2.dilate(big.astype(np.uint8), cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (21, 21))) > 0
    kept = np.isin(lab, np.unique(lab[closeby & d])) & d
    return near_of(d) & ~near_of(kept)


def load_frame(seq, out, f):
    """Ground truth > 0.5, colour, depth and fused masks, NMD classes, and "near a depth edge"."""
    g = alpha(f'{seq}/gt/alpha/{f:06d}.png') > 0.5
    c = rd(f'{out}/mask_color/{f:06d}.png') > 127
    d = rd(f'{out}/mask_depth/{f:06d}.png') > 127
    m = rd(f'{out}/mask/{f:06d}.png') > 127
    cls = rd(f'{out}/nmd_class/{f:06d}.png')
    return g, c, d, m, cls, near_of(d)


def f_measure(c):
    return 2 * c[0] / (2 * c[0] + c[1] + c[2])


seq_root, out_root = sys.argv[1], sys.argv[2]
names = ['fused', 'rule', 'union', 'rule_median3', 'union_median3', 'rule_chroma_floor3',
         'union_chroma_floor3', 'rule_deviation40', 'rule_far_speckle']
res = {n: [] for n in names}
rule_by_label = np.zeros(3)
wrong = right = 0
far_colour_only = np.zeros(4)  # person, not person; of them >= 1.5 steps ahead
for i in range(1, 8):
    seq, out = f'{seq_root}/actor-{i}', f'{out_root}/actor-{i}'
    bg = np.median(np.stack([rd(f'{seq}/color/{f:06d}.png') for f in range(0, 60, 3)]), 0).astype(np.float64)
    mm = (bg * bg).sum(2)
    cnt = {n: np.zeros(3) for n in names}
    for f in range(60, 500, 10):
        g, c, d, m, cls, near = load_frame(seq, out, f)
        t = rd(f'{out}/trimap/{f:06d}.png')
        I = rd(f'{seq}/color/{f:06d}.png').astype(np.float64)
        taken = m & near & c & ~d & (cls == 2)          # what the noise-depth rule removes
        rule_by_label += [np.sum(taken & (t == 0)), np.sum(taken & (t == 128)), np.sum(taken & (t == 255))]
        r = m & ~taken
        u = c | d
        med = lambda v: cv2.medianBlur(v.astype(np.uint8) * 255, 3) > 127
        # Colour shadow test with a noise floor of 3 levels in its chroma bound (depth-gated).
        b = (I * bg).sum(2) / np.maximum(mm, 1)
        cd = ((I - b[..., None] * bg) ** 2).sum(2)
        shadow = c & ~d & ((cls == 0) | (cls == 1)) & (b >= 0.05) & (b <= 0.95) & (cd <= 0.01 * b * b * mm + 9)
        dev = np.abs(I - bg).max(2)
        variants = {'fused': m, 'rule': r, 'union': u, 'rule_median3': med(r), 'union_median3': med(u),
                    'rule_chroma_floor3': r & ~shadow, 'union_chroma_floor3': (c & ~shadow) | d,
                    'rule_deviation40': r | (near & ~c & d & (cls == 0) & (dev >= 40)),
                    'rule_far_speckle': np.where(far_speckle_near(d), c & d, r)}
        for n, v in variants.items():
            cnt[n] += [np.sum(v & g), np.sum(v & ~g), np.sum(~v & g)]
        dis = c != d
        wrong += int(np.sum(dis & (r != g)))
        right += int(np.sum(dis & (r == g)))
    for n in names:
        res[n].append(f_measure(cnt[n]))
    print(f'actor-{i}', ' '.join(f'{n}={res[n][-1]:.4f}' for n in names), flush=True)
    # Far from a depth edge, colour-only pixels with measured depth that the fusion leaves out:
    # how far ahead of the background (the learning frames' median disparity, 1/8-px steps).
    depth0 = np.stack([rd(f'{seq}/depth/{f:06d}.png').astype(np.float64) for f in range(0, 60, 2)])
    with np.errstate(all='ignore'):
        bg_disp = np.nanmedian(np.where(depth0 > 0, 43.5 * 8000 / np.maximum(depth0, 1), np.nan), 0)
    for f in range(60, 500, 10):
        g, c, d, m, cls, near = load_frame(seq, out, f)
        raw = rd(f'{seq}/depth/{f:06d}.png').astype(np.float64)
        ahead = np.where(raw > 0, 43.5 * 8000 / np.maximum(raw, 1), np.nan) - bg_disp
        sel = ~near & c & ~d & (cls == 0) & ~m & np.isfinite(ahead)
        far_colour_only += [np.sum(sel & g), np.sum(sel & ~g), np.sum(sel & g & (ahead >= 1.5)),
                            np.sum(sel & ~g & (ahead >= 1.5))]
print('mean', ' '.join(f'{n}={np.mean(res[n]):.4f}' for n in names))
print('pixels the rule takes, by trimap label (background, unknown, foreground):', rule_by_label.astype(int))
print('where the masks disagree, with the rule: wrong', wrong, 'right', right)
print('far from a depth edge, colour-only, measured depth, left out: person %d, not %d; >= 1.5 steps '
      'ahead: person %d, not %d' % tuple(far_colour_only))
