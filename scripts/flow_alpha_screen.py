#!/usr/bin/env python3
"""The twenty-ninth session's screen of a motion-compensated recursive filter of temporal matting's
alpha (not built): on the unknown band, a_t <- (1 - w) a_t + w a'_{t-1}(x + flow), with Farneback
flow from frame t to t-1 on the grey colour and w = k exp(-r / (2 * 6^2)), r the 3x3 mean squared
colour residual between frame t and the warped frame t-1 (levels^2). Known pixels keep their
alpha. numpy + OpenCV (/usr/bin/python3). Result in src/matting/NOTES-matting.md ("Composite-gt04:
the cut edge and the band's bias", last bullets).

usage: scripts/flow_alpha_screen.py SEQ MATTE_OUT FIRST LAST [K,K,...]
  MATTE_OUT: `tele3d matte --stages all --method temporal --in SEQ --out ...` (alpha/, trimap/)
  FIRST..LAST: a run of consecutive frames, filtered from FIRST on (k = 0: the matte as it is).
Prints dtSSD (as `eval matte`: per frame over all pixels, x 100, mean), MAD and MSE (x 1e3), and
for the matte as it is the share of the summed dtSSD^2 at pixels whose trimap label changed
(entering or leaving the band), and at those whose truth stayed 0 or 1 there."""
import sys
import cv2
import numpy as np

seq, out, f0, f1 = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
ks = [float(k) for k in sys.argv[5].split(',')] if len(sys.argv) > 5 else [0.3, 0.5, 0.8]
load = lambda p: cv2.imread(p, cv2.IMREAD_UNCHANGED).astype(np.float64) / 65535.
colour = lambda t: cv2.imread(f'{seq}/color/{t:06d}.png').astype(np.float32)
grey = lambda c: cv2.cvtColor(c.astype(np.uint8), cv2.COLOR_BGR2GRAY)
H, W = load(f'{seq}/gt/alpha/{f0:06d}.png').shape
gx, gy = np.meshgrid(np.arange(W, dtype=np.float32), np.arange(H, dtype=np.float32))
scores = {k: [] for k in [0.0] + ks}
last = {}
split = {'all': 0.0, 'label changed': 0.0, 'label changed, truth still 0 or 1': 0.0}
for t in range(f0, f1 + 1):
    a, g = load(f'{out}/alpha/{t:06d}.png'), load(f'{seq}/gt/alpha/{t:06d}.png')
    c = colour(t)
    if t > f0:
        flow = cv2.calcOpticalFlowFarneback(grey(c), grey(colour(t - 1)), None, 0.5, 3, 15, 3, 5, 1.2, 0)
        mx, my = gx + flow[..., 0], gy + flow[..., 1]
        warped = cv2.remap(colour(t - 1), mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        conf = np.exp(-cv2.blur(((c - warped) ** 2).sum(2), (3, 3)) / (2 * 6.0 ** 2))
        unknown = cv2.imread(f'{out}/trimap/{t:06d}.png', cv2.IMREAD_UNCHANGED) == 128
        g0 = load(f'{seq}/gt/alpha/{t - 1:06d}.png')
        tri0 = cv2.imread(f'{out}/trimap/{t - 1:06d}.png', cv2.IMREAD_UNCHANGED)
        changed = cv2.imread(f'{out}/trimap/{t:06d}.png', cv2.IMREAD_UNCHANGED) != tri0
        d2 = ((a - last[0.0]) - (g - g0)) ** 2
        split['all'] += d2.sum()
        split['label changed'] += d2[changed].sum()
        split['label changed, truth still 0 or 1'] += d2[changed & (g == g0) & ((g == 0) | (g == 1))].sum()
    for k in scores:
        cur = a
        if k > 0 and t > f0:
            prev = cv2.remap(last[k].astype(np.float32), mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
            cur = np.where(unknown, (1 - k * conf) * a + k * conf * prev, a)
        if t > f0:
            d = (cur - last[k]) - (g - g0)
            scores[k].append((np.sqrt((d ** 2).mean()) * 100, np.abs(cur - g).mean() * 1e3, ((cur - g) ** 2).mean() * 1e3))
        last[k] = cur
for k, s in scores.items():
    m = np.mean(s, axis=0)
    print(f'k = {k:g}: dtSSD {m[0]:.4f}, MAD {m[1]:.3f}, MSE {m[2]:.4f}')
for k in list(split)[1:]:
    print(f'{k}: {split[k] / split["all"]:.3f} of the summed dtSSD^2')
