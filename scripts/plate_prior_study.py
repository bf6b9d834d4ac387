#!/usr/bin/env python3
"""The twenty-eighth session's screen of a plate prior in Levin's exact solve (numpy, scipy).

    plate_prior_study.py SEQ MATTE_OUT BACKGROUND_FRAMES WINDOWS GAMMA:C[,GAMMA:C...]

SEQ: a tele3d sequence with ground truth; MATTE_OUT: `tele3d matte --stages all` output of it
(trimap/, depth_filled/, nmd_class/ are read); WINDOWS: FIRST-LAST,... of consecutive frames.
Solves closed-form matting (3x3 windows, eps 1e-7, lambda 100, the band's windows only) on each
frame's trimap, without and with a data term towards alpha 0 on unknown pixels of weight
gamma * max(0, 1 - cd^2 / C^2) where the colour I is the clean plate B (the mean of the learning
frames) times a brightness ratio s = I.B / |B|^2 in [0.05, 1.05], cd = |I - s B| / |s B|, and no
measured depth lies more than 2 disparity steps in front of the learning frames' median depth
(the kernel PlateLikeness gates by stage 1's depth-ahead mask the same way). Prints MAD, MSE and
dtSSD (as `tele3d eval matte` defines them) over the windows' frames. Approximations: B and the
depth model are plain means/medians, not stage 1's mixtures. Result: src/matting/NOTES-matting.md,
"Plate prior".
"""
import json
import sys

import cv2
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

EPS, LAMBDA, S_LO, S_HI, GATE_STEPS = 1e-7, 100.0, 0.05, 1.05, 2.0


def read(path):
    return cv2.imread(path, cv2.IMREAD_UNCHANGED)


def window_indices(unknown):
    """Flat pixel indices (n x 9) of the 3x3 windows that touch an unknown pixel."""
    w = unknown.shape[1]
    win = cv2.dilate(unknown.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
    win[0, :] = win[-1, :] = win[:, 0] = win[:, -1] = False
    cy, cx = np.nonzero(win)
    return np.stack([(cy + dy) * w + (cx + dx) for dy in (-1, 0, 1) for dx in (-1, 0, 1)], 1)


def assemble(idx, val, size):
    """The sparse sum of the windows' 9x9 matrices val (n x 9 x 9) over their pixels idx."""
    rows, cols = np.repeat(idx, 9, 1).ravel(), np.tile(idx, (1, 9)).ravel()
    return sp.csr_matrix((val.ravel(), (rows, cols)), shape=(size, size))


def laplacian(image, unknown):
    """Levin's matting Laplacian over the 3x3 windows that touch an unknown pixel."""
    idx = window_indices(unknown)
    pix = image.reshape(-1, 3)[idx]
    d = pix - pix.mean(1, keepdims=True)
    inv = np.linalg.inv(np.einsum('nki,nkj->nij', d, d) / 9 + EPS / 9 * np.eye(3))
    val = np.eye(9)[None] - (1 + np.einsum('nki,nij,nlj->nkl', d, inv, d)) / 9
    return assemble(idx, val, unknown.size)


def solve(lap, tri, extra=0.0):
    """(L + lambda D + diag(extra)) alpha = lambda beta over the pixels some window touches and the
    unknowns; the other known pixels keep their label. extra: a per-pixel data weight (or 0)."""
    unknown = tri == 128
    ids = np.nonzero(np.asarray(abs(lap).sum(1) > 0).ravel() | unknown.ravel())[0]
    known = (~unknown).ravel().astype(float)[ids]
    beta = (tri == 255).ravel().astype(float)[ids]
    diag = LAMBDA * known + (np.ravel(extra)[ids] if np.ndim(extra) else extra)
    x = sla.spsolve((lap[ids][:, ids] + sp.diags(diag)).tocsc(), LAMBDA * beta)
    alpha = (tri == 255).astype(float).ravel()
    alpha[ids] = np.clip(x, 0, 1)
    return alpha.reshape(tri.shape)


def main():
    seq, out, bgn = sys.argv[1], sys.argv[2], int(sys.argv[3])
    windows = [tuple(int(v) for v in w.split('-')) for w in sys.argv[4].split(',')]
    settings = [(0.0, 1.0)] + [tuple(float(v) for v in p.split(':')) for p in sys.argv[5].split(',')]
    meta = json.load(open(f'{seq}/sequence.json'))
    steps_per_inv_m = meta['intrinsics']['fx'] * meta.get('baseline_m', 0.075) * meta.get('disparity_subpixel', 8.0)
    plate = np.mean([read(f'{seq}/color/{i:06d}.png').astype(np.float64) for i in range(bgn)], axis=0)
    plate_depth = np.median([read(f'{seq}/depth/{i:06d}.png').astype(np.float64) for i in range(bgn)], axis=0) / 1e3
    alphas = {k: {} for k in settings}
    truth, errors = {}, {k: [] for k in settings}
    for a, b in windows:
        for f in range(a, b + 1):
            colour = read(f'{seq}/color/{f:06d}.png').astype(np.float64)
            tri = read(f'{out}/trimap/{f:06d}.png')
            g = read(f'{seq}/gt/alpha/{f:06d}.png').astype(np.float64)
            g /= 65535.0 if g.max() > 255 else 255.0
            unknown = tri == 128
            lap = laplacian(colour[..., ::-1] / 255.0, unknown)
            s = (colour * plate).sum(2) / np.maximum((plate * plate).sum(2), 1)
            cd = np.sqrt(((colour - s[..., None] * plate) ** 2).sum(2)) / np.maximum(
                s * np.sqrt((plate * plate).sum(2)), 1e-6)
            z = read(f'{out}/depth_filled/{f:06d}.png').astype(np.float64) / 1e3
            measured = read(f'{out}/nmd_class/{f:06d}.png') == 0
            with np.errstate(divide='ignore', invalid='ignore'):
                ahead = measured & (z > 0) & (plate_depth > 0) & ((1 / z - 1 / plate_depth) * steps_per_inv_m > GATE_STEPS)
            for gamma, c in settings:
                w = gamma * np.maximum(0, 1 - cd ** 2 / (c * c)) * ((s >= S_LO) & (s <= S_HI)) * unknown * ~ahead
                alpha = solve(lap, tri, w)
                alphas[(gamma, c)][f] = alpha
                errors[(gamma, c)].append((np.abs(alpha - g).mean() * 1e3, ((alpha - g) ** 2).mean() * 1e3))
            truth[f] = g
    for k in settings:
        dt = [np.sqrt((((alphas[k][t] - alphas[k][t - 1]) - (truth[t] - truth[t - 1])) ** 2).mean()) * 100
              for a, b in windows for t in range(a + 1, b + 1)]
        mad, mse = np.mean(errors[k], 0)
        print(f'{seq} gamma {k[0]} C {k[1]}: MAD {mad:.3f} MSE {mse:.3f} dtSSD {np.mean(dt):.3f}', flush=True)


if __name__ == '__main__':
    main()
