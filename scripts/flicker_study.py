#!/usr/bin/env python3
"""One-off study of where the flicker (dtSSD) of two mattings of one sequence comes from
(src/matting/NOTES-matting.md, "Where the flicker is", twenty-first session). numpy + OpenCV.

usage: scripts/flicker_study.py SEQ TEMPORAL_OUT CLOSED_FORM_OUT [FIRST]
  SEQ: e.g. `tele3d synth --scene actor-1 --out SEQ`
  *_OUT: `tele3d matte --stages all --method temporal|closed-form:solver=global --in SEQ --out ...`
  FIRST: first frame of the transitions (default 62: after the 60 background frames and the first)

Per method: summed dtSSD^2 per transition and its shares by trimap label pair and by jump size,
the share of the 20 worst transitions, the squared alpha error of the median frame and of the
worst ones, with the part at known pixels (the trimap's labels), and the exact closed-form's MAE
in the unknown band by L1 distance to the nearest known pixel; then both methods by the
silhouette's speed."""
import sys
import cv2
import numpy as np

rd = lambda p: cv2.imread(p, cv2.IMREAD_UNCHANGED)


def alpha(p):
    a = rd(p).astype(np.float64)
    a = a[..., 0] if a.ndim == 3 else a
    return a / (65535. if a.max() > 255 else 255.)


seq, outs = sys.argv[1], {'temporal': sys.argv[2], 'closed-form': sys.argv[3]}
first = int(sys.argv[4]) if len(sys.argv) > 4 else 62
frames = sorted(int(p[:6]) for p in __import__('os').listdir(f'{outs["temporal"]}/alpha'))
frames = [f for f in frames if f >= first - 1]
for name, out in outs.items():
    tot = 0.
    shares = {'label changed': 0., 'unknown in both': 0., 'known in both': 0.}
    jumps = np.zeros(4)
    per_frame = []
    band = {}
    prev = None
    for f in frames:
        a, g, t = alpha(f'{out}/alpha/{f:06d}.png'), alpha(f'{seq}/gt/alpha/{f:06d}.png'), rd(f'{out}/trimap/{f:06d}.png')
        sq = (a - g) ** 2
        if name == 'closed-form':
            unk = t == 128
            dfg = cv2.distanceTransform((t != 255).astype(np.uint8), cv2.DIST_L1, 3)
            dbg = cv2.distanceTransform((t != 0).astype(np.uint8), cv2.DIST_L1, 3)
            for side, dd, closer in (('fg', dfg, dfg < dbg), ('bg', dbg, dbg < dfg)):
                for k in (1, 3, 5, 6):
                    s = unk & (dd == k) & closer
                    e = band.setdefault((side, k), [0, 0.])
                    e[0] += s.sum(); e[1] += np.abs(a - g)[s].sum()
        if prev is not None:
            ap, gp, tp = prev
            j = (a - ap) - (g - gp)
            e2 = j ** 2
            tot += e2.sum()
            shares['label changed'] += e2[(tp == 128) != (t == 128)].sum()
            shares['unknown in both'] += e2[(tp == 128) & (t == 128)].sum()
            shares['known in both'] += e2[(tp != 128) & (t != 128)].sum()
            aj = np.abs(j)
            for k, (lo, hi) in enumerate(((0, .05), (.05, .2), (.2, .5), (.5, 9))):
                jumps[k] += e2[(aj >= lo) & (aj < hi)].sum()
            per_frame.append((e2.sum(), f, sq.sum(), sq[t != 128].sum()))
        prev = (a, g, t)
    n = len(per_frame)
    print(f'{name}: summed dtSSD^2 per transition {tot / n:.1f} over {n} transitions')
    print('  shares:', {k: round(v / tot, 3) for k, v in shares.items()},
          'jumps <0.05 / 0.05-0.2 / 0.2-0.5 / >0.5:', (jumps / tot).round(3))
    worst = sorted(per_frame, reverse=True)[:20]
    print(f'  20 worst transitions: share {sum(w[0] for w in worst) / tot:.3f}, frames {sorted(w[1] for w in worst)}')
    print(f'  squared alpha error per frame: median {np.median([p[2] for p in per_frame]):.0f}, '
          f'90th percentile {np.percentile([p[2] for p in per_frame], 90):.0f}; median at known pixels '
          f'{np.median([p[3] for p in per_frame]):.1f}')
    print('  worst frames (frame, squared error, at known pixels):',
          [(w[1], round(w[2]), round(w[3])) for w in sorted(worst, key=lambda w: w[1])])
    for w in sorted(worst, key=lambda w: w[1]):
        f = w[1]
        g, t = alpha(f'{seq}/gt/alpha/{f:06d}.png'), rd(f'{out}/trimap/{f:06d}.png')
        s = (t == 0) & (g > 0.5)
        if s.sum() >= 100:  # a person part labelled known background
            c = rd(f'{out}/mask_color/{f:06d}.png') > 127
            d = rd(f'{out}/mask_depth/{f:06d}.png') > 127
            ys, xs = np.nonzero(s)
            print(f'  frame {f}: {s.sum()} px of alpha > 0.5 known background, x {xs.min()}-{xs.max()} '
                  f'rows {ys.min()}-{ys.max()}, colour mask {c[s].mean():.2f}, depth mask {d[s].mean():.2f}')
    if band:
        print('  band MAE by distance to a known pixel:',
              {f'{s} {k} px': round(v[1] / max(v[0], 1), 4) for (s, k), v in sorted(band.items())})

# By the silhouette's speed (twenty-second session): per transition, sum |g_t - g_t-1| over the
# ground truth's gradient magnitude (central differences), i.e. px per frame along the contour;
# the two methods' summed dtSSD^2 per speed bin and their ratio.
bins = [0, 0.5, 1, 2, 4, np.inf]
acc = np.zeros((len(bins) - 1, 3))
prev = None
for f in frames:
    g = alpha(f'{seq}/gt/alpha/{f:06d}.png')
    a = {n: alpha(f'{o}/alpha/{f:06d}.png') for n, o in outs.items()}
    if prev is not None:
        gp, ap = prev
        gy, gx = np.gradient(g)
        speed = np.abs(g - gp).sum() / max(np.hypot(gx, gy).sum(), 1.)
        k = int(np.searchsorted(bins, speed, side='right')) - 1
        acc[k] += [1] + [(((a[n] - ap[n]) - (g - gp)) ** 2).sum() for n in outs]
    prev = (g, a)
print('by silhouette speed (px per frame): transitions, dtSSD^2 per transition temporal / closed-form, ratio, sqrt')
for k in range(len(bins) - 1):
    n, ta, tb = acc[k]
    if n:
        print(f'  {bins[k]}-{bins[k + 1]}: {int(n)}, {ta / n:.1f} / {tb / n:.1f}, {ta / tb:.3f}, {np.sqrt(ta / tb):.3f}')
