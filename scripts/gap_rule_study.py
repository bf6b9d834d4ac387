#!/usr/bin/env python3
"""One-off study: would a cap on the gap rule's own colour deviation keep its gaps on the actors
and drop the false ones on a textured foreground? (src/matting/NOTES-foreground.md, "Gap lines
on a textured foreground", twenty-fifth session). numpy + OpenCV.

usage: scripts/gap_rule_study.py SEQ TRIMAP_GAPS TRIMAP_NO_GAPS BACKGROUND_FRAMES [CAPS [RATIOS]]
  SEQ: a sequence with gt/alpha whose frame 0 shows the background alone
  TRIMAP_GAPS: `tele3d matte --stages trimap --in SEQ --out TRIMAP_GAPS` (the default rule)
  TRIMAP_NO_GAPS: the same with `--gap-contrast 0`
  CAPS: comma-separated caps T on the gap pixel's own deviation, in levels (default 8,16,32)
  RATIOS: comma-separated caps r, in per cent, on its deviation against the nearer side's
    (deviation <= r/100 min(side deviations); default 50,25)

It re-applies TrimapGapLines (mask_impl.h: deviation more than 40 levels below that of both
pixels k = 2..8 px away along one of four directions, in the known foreground; grown by the
5x5 diamond) to the trimap without gaps, with the deviation approximated as the largest
per-channel |colour - frame 0's colour| (the kernel uses the colour model's top Gaussian). The
first line says on what share of pixels the emulation gives the tool's gap trimap. Then, per
variant, over every 10th frame from BACKGROUND_FRAMES + 6: pixels opened per frame, the share
of them with ground-truth alpha 1, and the fraction of fractional-alpha pixels inside the
unknown band (issue 5's coverage, here over these frames only)."""
import glob
import sys

import cv2
import numpy as np


def read_alpha(path):
    a = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    return a.astype(np.float64) / (65535.0 if a.dtype == np.uint16 else 255.0)


def shift(a, dx, dy):
    """a(x + dx, y + dy) with clamped borders, as the kernel's dev_at."""
    h, w = a.shape
    ys = np.clip(np.arange(h) + dy, 0, h - 1)
    xs = np.clip(np.arange(w) + dx, 0, w - 1)
    return a[ys][:, xs]


def gap_cores(dev, known_fg, cap, ratio):
    core = np.zeros(dev.shape, bool)
    for k in range(2, 9):
        for ux, uy in [(1, 0), (0, 1), (1, 1), (1, -1)]:
            a, b = shift(dev, -k * ux, -k * uy), shift(dev, k * ux, k * uy)
            core |= (a - dev > 40) & (b - dev > 40) & (dev * 100 <= ratio * np.minimum(a, b))
    return core & known_fg & (dev <= cap)


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    seq, with_gaps, without, learn = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
    caps = [int(x) for x in sys.argv[5].split(',')] if len(sys.argv) > 5 else [8, 16, 32]
    ratios = [int(x) for x in sys.argv[6].split(',')] if len(sys.argv) > 6 else [50, 25]
    variants = [('rule as built', 255, 10**6)] + [(f'cap {t} levels', t, 10**6) for t in caps] + \
               [(f'ratio {r} %', 255, r) for r in ratios]
    for folder in (f'{seq}/color', f'{seq}/gt/alpha', f'{with_gaps}/trimap', f'{without}/trimap'):
        if not glob.glob(f'{folder}/*.png'):
            sys.exit(f'gap_rule_study: {folder}: no PNG frames (run without arguments for the usage)')
    background = cv2.imread(f'{seq}/color/000000.png').astype(int)
    diamond = cv2.getStructuringElement(cv2.MORPH_CROSS, (5, 5))
    diamond[1, 1] = diamond[1, 3] = diamond[3, 1] = diamond[3, 3] = 1
    names = sorted(glob.glob(f'{without}/trimap/*.png'))
    frames = [int(p[-10:-4]) for p in names][learn + 6::10]
    tally = {v[0]: np.zeros(4) for v in variants}
    agree = np.zeros(2)
    for f in frames:
        t0 = cv2.imread(f'{without}/trimap/{f:06d}.png', 0)
        t1 = cv2.imread(f'{with_gaps}/trimap/{f:06d}.png', 0)
        g = read_alpha(f'{seq}/gt/alpha/{f:06d}.png')
        colour = cv2.imread(f'{seq}/color/{f:06d}.png').astype(int)
        dev = np.minimum(np.abs(colour - background).max(axis=2), 255)
        fractional = (g > 0.002) & (g < 0.998)
        for name, cap, ratio in variants:
            grown = cv2.dilate(gap_cores(dev, t0 == 255, cap, ratio).astype(np.uint8), diamond) > 0
            opened = grown & (t0 == 255)
            unknown = (t0 == 128) | opened
            if name == 'rule as built':
                agree += [(unknown == (t1 == 128)).sum(), unknown.size]
            tally[name] += [opened.sum(), (opened & (g > 0.999)).sum(), (unknown & fractional).sum(),
                            fractional.sum()]
    print(f'emulation = the tool\'s gap trimap on {agree[0] / agree[1]:.5f} of pixels ({len(frames)} frames)')
    for name, _, _ in variants:
        n, ones, inside, frac = tally[name]
        print(f'{name:>14}: opened {n / len(frames):7.0f} px/frame, alpha 1 {ones / max(n, 1):.3f}, '
              f'coverage {inside / max(frac, 1):.4f}')


if __name__ == '__main__':
    main()
