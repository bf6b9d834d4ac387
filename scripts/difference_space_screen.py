#!/usr/bin/env python3
"""The thirtieth session's screen of closed-form matting in the clean plate's difference space
(numpy, scipy; result in src/matting/NOTES-matting.md, "Thirtieth session").

    difference_space_screen.py SEQ TRIMAP_DIR BACKGROUND_FRAMES WINDOWS GAMMA[,GAMMA...]

SEQ: a tele3d sequence with ground truth; TRIMAP_DIR: the trimap/ folder of `tele3d matte
--stages trimap` on it; WINDOWS: FIRST-LAST,... of consecutive frames. With the clean plate B (the
mean of the learning frames) known, a 3x3 window's affine model is alpha = a.(I - B) + b, plus a
virtual pixel of difference 0 and alpha 0 of weight gamma: gamma 0 is Levin's model over I - B
(the same as over I where B is constant in the window), gamma -> infinity forces b = 0, i.e.
alpha = 0 exactly where I = B. Each window's matrix is I - X (X^T X + diag(eps, eps, eps,
gamma))^-1 X^T, X = [I - B, 1]. Solved as (L + lambda D) alpha = lambda beta beside Levin's own
Laplacian (plate_prior_study.laplacian); prints MSE per frame, then MAD, MSE, the band's summed
squared error and dtSSD (as `tele3d eval matte` defines them) per model.
"""
import sys

import numpy as np

from plate_prior_study import EPS, assemble, laplacian, read, solve, window_indices


def difference_laplacian(diff, unknown, gamma):
    idx = window_indices(unknown)
    X = np.concatenate([diff.reshape(-1, 3)[idx], np.ones(idx.shape + (1,))], 2)
    M = np.einsum('nki,nkj->nij', X, X) + np.diag([EPS, EPS, EPS, gamma])[None]
    return assemble(idx, np.eye(9)[None] - np.einsum('nki,nij,nlj->nkl', X, np.linalg.inv(M), X), unknown.size)


def main():
    seq, tdir, bgn = sys.argv[1], sys.argv[2], int(sys.argv[3])
    windows = [tuple(int(v) for v in w.split('-')) for w in sys.argv[4].split(',')]
    gammas = [float(g) for g in sys.argv[5].split(',')]
    plate = np.mean([read(f'{seq}/color/{i:06d}.png').astype(np.float64) for i in range(bgn)], 0)[..., ::-1] / 255
    names = ['levin'] + [f'gamma={g:g}' for g in gammas]
    alphas, errors, band, truth = {k: {} for k in names}, {k: [] for k in names}, {k: [] for k in names}, {}
    for a, b in windows:
        for f in range(a, b + 1):
            image = read(f'{seq}/color/{f:06d}.png').astype(np.float64)[..., ::-1] / 255
            tri = read(f'{tdir}/{f:06d}.png')
            g = read(f'{seq}/gt/alpha/{f:06d}.png').astype(np.float64)
            g /= 65535.0 if g.max() > 255 else 255.0
            truth[f] = g
            for k, gamma in zip(names, [None] + gammas):
                lap = laplacian(image, tri == 128) if gamma is None else difference_laplacian(image - plate, tri == 128, gamma)
                x = solve(lap, tri)
                alphas[k][f] = x
                errors[k].append((np.abs(x - g).mean() * 1e3, ((x - g) ** 2).mean() * 1e3))
                band[k].append(((x - g)[tri == 128] ** 2).sum())
            print(f, ' '.join(f'{k} MSE {errors[k][-1][1]:.3f}' for k in names), flush=True)
    for k in names:
        dt = [np.sqrt((((alphas[k][t] - alphas[k][t - 1]) - (truth[t] - truth[t - 1])) ** 2).mean()) * 100
              for a, b in windows for t in range(a + 1, b + 1)]
        mad, mse = np.mean(errors[k], 0)
        print(f'{k}: MAD {mad:.3f} MSE {mse:.3f} band squared error {np.mean(band[k]):.1f} dtSSD {np.mean(dt):.3f}')


if __name__ == '__main__':
    main()
