#!/usr/bin/env python3
"""One-off study: how much of a composite's dtSSD would remain if the matte were perfectly coherent
in the moving foreground's frame? (src/matting/NOTES-matting.md, "Composites: the error moves with
the foreground", twenty-sixth session). numpy + OpenCV (Debian's python3-opencv, /usr/bin/python3).

usage: scripts/composite_rigid_floor.py SEQ WINDOWS MATTE_OUT [MATTE_OUT ...]
  SEQ: a `tele3d synth --scene composite` sequence (gt/alpha and gt/meta.json's per-frame centre_px)
  WINDOWS: the scored windows, e.g. 36-41,96-101,155-160,215-220 (as `tele3d eval matte --windows`)
  MATTE_OUT: `tele3d matte --stages all --in SEQ --out MATTE_OUT --method M` (alpha/)

The composite's foreground moves rigidly by (dx, dy) = the change of centre_px between frames. With
e_t = alpha_t - g_t, per transition t-1 -> t inside a window, over all pixels:
  actual:   e_t - e_t-1                (what dtSSD squares and sums)
  rigid:    W(e_t-1) - e_t-1           (W: e_t-1 moved by (dx, dy), Lanczos): the dtSSD of a matte
                                        whose error is exactly the previous frame's, moved with the
                                        foreground, i.e. perfectly coherent in the object's frame
  residual: e_t - W(e_t-1)             (how the error changes relative to the foreground)
  gt check: W(g_t-1) - g_t             (resampling: how far the moved ground truth is from the next)
Each printed as 100 sqrt(sum / (transitions * pixels)): dtSSD's units, but the root of the mean
square over all transitions, not the mean of per-frame roots that `tele3d eval matte` reports."""
import json
import sys

import cv2
import numpy as np


def read_alpha(path):
    a = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if a is None:
        sys.exit(f'composite_rigid_floor.py: cannot read {path}')
    a = a[..., 0] if a.ndim == 3 else a
    return a.astype(np.float64) / (65535.0 if a.dtype == np.uint16 else 255.0)


def moved(img, dx, dy):
    m = np.float32([[1, 0, dx], [0, 1, dy]])
    return cv2.warpAffine(img, m, (img.shape[1], img.shape[0]), flags=cv2.INTER_LANCZOS4,
                          borderMode=cv2.BORDER_REPLICATE)


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__.split('\n\n')[1])
    seq, outs = sys.argv[1], sys.argv[3:]
    try:
        windows = [tuple(int(v) for v in w.split('-')) for w in sys.argv[2].split(',')]
        meta = json.load(open(f'{seq}/gt/meta.json'))
        centre = {f['frame']: f['centre_px'] for f in meta['frames']}
    except (ValueError, OSError, KeyError) as e:
        sys.exit(f'composite_rigid_floor.py: {e}')
    for w in windows:  # FIRST-LAST, both frames of SEQ
        if len(w) != 2 or w[0] >= w[1] or w[0] not in centre or w[1] not in centre:
            sys.exit(f'composite_rigid_floor.py: window {"-".join(map(str, w))} is not FIRST-LAST '
                     f'with FIRST < LAST inside {seq}\'s {len(centre)} frames')
    gt = lambda f: read_alpha(f'{seq}/gt/alpha/{f:06d}.png')
    for out in outs:
        sums = dict(actual=0.0, rigid=0.0, residual=0.0, gt_check=0.0)
        n = pixels = 0
        for first, last in windows:
            for t in range(first + 1, last + 1):
                dx, dy = (centre[t][i] - centre[t - 1][i] for i in (0, 1))
                g0, g1 = gt(t - 1), gt(t)
                e0 = read_alpha(f'{out}/alpha/{t - 1:06d}.png') - g0
                e1 = read_alpha(f'{out}/alpha/{t:06d}.png') - g1
                w = moved(e0, dx, dy)
                sums['actual'] += ((e1 - e0) ** 2).sum()
                sums['rigid'] += ((w - e0) ** 2).sum()
                sums['residual'] += ((e1 - w) ** 2).sum()
                sums['gt_check'] += ((moved(g0, dx, dy) - g1) ** 2).sum()
                n += 1
                pixels = e0.size
        print(out + ': ' + '  '.join(f'{k} {100 * np.sqrt(v / (n * pixels)):.3f}' for k, v in sums.items()))


if __name__ == '__main__':
    main()
