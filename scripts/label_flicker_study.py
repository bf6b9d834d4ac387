#!/usr/bin/env python3
"""One-off study (thirty-second session; src/matting/NOTES-matting.md, "Thirty-second session"):
where a matting's error and flicker lie relative to its trimap. numpy + OpenCV.

usage: scripts/label_flicker_study.py SEQ MATTE_OUT FIRST LAST [SPECK_PX]
  SEQ: a sequence with gt/alpha (e.g. `tele3d synth --scene actor-1 --out SEQ`)
  MATTE_OUT: `tele3d matte --stages all --method M --in SEQ --out MATTE_OUT` (one continuous run)
  FIRST..LAST: the frames scored (transitions FIRST-1 -> FIRST .. LAST-1 -> LAST)
  SPECK_PX: largest unknown component counted as a speck in the known foreground (default 100)

Prints, over the frames:
  - the shares of the absolute and the squared alpha error in known foreground, known background
    and the unknown band;
  - the unknown specks (4-connected components of at most SPECK_PX pixels that touch neither known
    background, 8-neighbourhood, nor the image border): pixels per frame, their mean true alpha,
    and their shares of the squared error and of dtSSD^2;
  - the shares of dtSSD^2 = sum ((a_t - a_t-1) - (g_t - g_t-1))^2 at pixels whose label changed
    between the frames, of those where the truth did not change in the 3x3 window (|dg| <= 1e-3),
    or where the raw colour did not (every channel within 6 levels in the 3x3 window: the
    still alpha's test, without its running mean), and at pixels unknown in both frames with
    the truth still."""
import sys

import cv2
import numpy as np


def alpha(path):
    a = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    return a.astype(np.float64) / (65535.0 if a.dtype == np.uint16 else 255.0)


def specks(trimap, max_px):
    n, lab, st, _ = cv2.connectedComponentsWithStats((trimap == 128).astype(np.uint8), connectivity=4)
    near_bg = cv2.dilate((trimap == 0).astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
    h, w = trimap.shape
    keep = np.zeros(n, bool)
    for k in range(1, n):
        x, y, bw, bh, area = st[k]
        keep[k] = area <= max_px and x > 0 and y > 0 and x + bw < w and y + bh < h
    out = keep[lab]
    for k in np.unique(lab[out & near_bg]):
        out &= lab != k
    return out


def main():
    seq, out, first, last = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    max_px = int(sys.argv[5]) if len(sys.argv) > 5 else 100
    k3 = np.ones((3, 3), np.uint8)
    err = {r: [0.0, 0.0] for r in ("known fg", "known bg", "unknown")}
    sq_total = speck_sq = speck_px = 0.0
    speck_truth = []
    flick = dict.fromkeys(("all", "label changed", "changed, truth still", "changed, colour still",
                           "unknown both, truth still", "specks"), 0.0)
    prev = None
    for f in range(first - 1, last + 1):
        name = f"{f:06d}.png"
        g, a = alpha(f"{seq}/gt/alpha/{name}"), alpha(f"{out}/alpha/{name}")
        t = cv2.imread(f"{out}/trimap/{name}", cv2.IMREAD_GRAYSCALE)
        c = cv2.imread(f"{seq}/color/{name}").astype(np.int16)
        s = specks(t, max_px)
        if f >= first:
            e = a - g
            for r, m in (("known fg", t == 255), ("known bg", t == 0), ("unknown", t == 128)):
                err[r][0] += np.abs(e[m]).sum()
                err[r][1] += (e[m] ** 2).sum()
            sq_total += (e ** 2).sum()
            speck_sq += (e[s] ** 2).sum()
            speck_px += s.sum()
            speck_truth.append(g[s])
            g0, a0, t0, c0, s0 = prev
            d2 = ((a - a0) - (g - g0)) ** 2
            truth_still = cv2.dilate((np.abs(g - g0) > 1e-3).astype(np.uint8), k3) == 0
            colour_still = cv2.dilate((np.abs(c - c0).max(axis=2) > 6).astype(np.uint8), k3) == 0
            changed = t != t0
            for key, m in (("all", np.ones_like(changed)), ("label changed", changed),
                           ("changed, truth still", changed & truth_still),
                           ("changed, colour still", changed & colour_still),
                           ("unknown both, truth still", (t == 128) & (t0 == 128) & truth_still),
                           ("specks", s | s0)):
                flick[key] += d2[m].sum()
        prev = (g, a, t, c, s)
    n = last - first + 1
    abs_all = sum(v[0] for v in err.values())
    sq_all = sum(v[1] for v in err.values())
    for r, (ab, sq) in err.items():
        print(f"{r:10s} share of |e| {ab / abs_all:.3f}, of e^2 {sq / sq_all:.3f}")
    truth = np.concatenate(speck_truth) if speck_truth else np.zeros(0)
    print(f"specks <= {max_px} px: {speck_px / n:.0f} px per frame, mean truth "
          f"{truth.mean() if truth.size else float('nan'):.3f}, share of e^2 {speck_sq / sq_total:.3f}, "
          f"of dtSSD^2 {flick['specks'] / flick['all']:.3f}")
    for key in ("label changed", "changed, truth still", "changed, colour still", "unknown both, truth still"):
        print(f"dtSSD^2 share, {key}: {flick[key] / flick['all']:.3f}")


if __name__ == "__main__":
    main()
