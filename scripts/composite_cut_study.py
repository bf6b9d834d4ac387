#!/usr/bin/env python3
"""The twenty-ninth session's study of a composite's alpha error at the foreground image's straight
bottom edge (the alphamatting image ends there, so the composite's foreground ends in a horizontal
cut of alpha 1 -> 0 over the background), and of the unknown band's bias by ground-truth alpha.
numpy + OpenCV (Debian's python3-opencv, /usr/bin/python3). Result in src/matting/NOTES-matting.md,
"Composite-gt04: the cut edge and the band's bias".

usage: scripts/composite_cut_study.py SEQ WINDOWS MATTE_OUT...
  SEQ: `tele3d synth --scene composite` with reproduce's parameters (composite-gt04)
  WINDOWS: reproduce's scored windows, e.g. 36-41,96-101,155-160,215-220
  MATTE_OUT: `tele3d matte --stages all --background-frames 30 --method M --in SEQ --out ...`

"At the cut": the 22 rows above the lowest row with ground-truth alpha > 0.5 and the 4 below it.
dtSSD as `eval matte` computes it (per frame over all pixels, x 100, mean over the windows'
transitions), and once more with the cut's rows left out of the sum (the same N). "Contraction":
the band's squared error left after an oracle contraction about 0.5, 0.5 + c (alpha - 0.5), as a
fraction of the matte's own (the best c is chosen with the truth)."""
import sys
import cv2
import numpy as np

seq, windows, outs = sys.argv[1], sys.argv[2], sys.argv[3:]
wins = [tuple(int(v) for v in w.split('-')) for w in windows.split(',')]
load = lambda p: cv2.imread(p, cv2.IMREAD_UNCHANGED).astype(np.float64) / 65535.
gt = lambda t: load(f'{seq}/gt/alpha/{t:06d}.png')
bins = [(0, 1e-3), (1e-3, 0.5), (0.5, 0.999), (0.999, 1.1)]
for out in outs:
    al = lambda t: load(f'{out}/alpha/{t:06d}.png')
    sq = sq_cut = ad = ad_cut = 0.0
    dt, dt_cut = [], []
    band = {b: [0, 0.0, 0.0, 0.0] for b in bins}  # pixels, squared error, sum alpha, sum truth
    factors = [1.0, 0.9, 0.8, 0.7]
    contracted = [0.0] * len(factors)
    for w0, w1 in wins:
        for t in range(w0, w1 + 1):
            g, a = gt(t), al(t)
            yb = np.nonzero(g > 0.5)[0].max()
            cut = np.zeros(g.shape, bool)
            cut[max(0, yb - 22):yb + 5] = True
            e = a - g
            sq += (e ** 2).sum(); sq_cut += (e[cut] ** 2).sum()
            ad += np.abs(e).sum(); ad_cut += np.abs(e[cut]).sum()
            unknown = cv2.imread(f'{out}/trimap/{t:06d}.png', cv2.IMREAD_UNCHANGED) == 128
            for i, c in enumerate(factors):
                contracted[i] += ((np.clip(0.5 + c * (a - 0.5), 0, 1) - g)[unknown] ** 2).sum()
            for lo, hi in bins:
                m = unknown & (g >= lo) & (g < hi)
                band[(lo, hi)][0] += m.sum(); band[(lo, hi)][1] += (e[m] ** 2).sum()
                band[(lo, hi)][2] += a[m].sum(); band[(lo, hi)][3] += g[m].sum()
            if t > w0:
                d2 = (e - (al(t - 1) - gt(t - 1))) ** 2
                dt.append(np.sqrt(d2.mean()) * 100)
                dt_cut.append(np.sqrt(d2[~cut].sum() / d2.size) * 100)
    print(f'{out}: share of the squared error at the cut {sq_cut / sq:.3f}, of the absolute {ad_cut / ad:.3f}; '
          f'dtSSD {np.mean(dt):.3f}, without the cut rows {np.mean(dt_cut):.3f}')
    for (lo, hi), (n, s, sa, sg) in band.items():
        if n:
            print(f'  band, truth in [{lo:g}, {hi:g}): {n} px, squared error {s:.1f}, mean alpha {sa / n:.3f} vs truth {sg / n:.3f}')
    print('  contraction ' + ', '.join(f'c = {c:g}: {v / contracted[0]:.3f}' for c, v in zip(factors, contracted)))
