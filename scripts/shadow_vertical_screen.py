#!/usr/bin/env python3
"""One-off screen (thirty-second session; src/matting/NOTES-foreground.md, "Shadow detection"):
would the rows above and below tell the occluder's own NMD pixels from its shadow? numpy + OpenCV.

usage: scripts/shadow_vertical_screen.py SEQ TRIMAP_OUT [FIRST [LAST [STEP]]]
  SEQ: `tele3d synth --scene actor-N --out SEQ` (gt/nmd holds the NMD labels)
  TRIMAP_OUT: `tele3d matte --stages trimap --in SEQ --out TRIMAP_OUT` (nmd_class/)
  frames FIRST..LAST every STEP (default 80..499 every 10)

A pixel that stage 2 calls shadow is reclassified as noise where its upper or lower neighbour
(or both) measures a depth within 5 % of the run's left (occluder) depth and nearer than 0.9 of
its right depth: a pixel whose column the occluder still covers in the next row. Prints P / R of
"shadow" against the labels (as `eval masks` scores them: NMD pixels of the raw depth) as it is
and with each rule."""
import sys

import cv2
import numpy as np


def fill_along_rows(depth, reverse):
    out = np.zeros_like(depth)
    cur = np.zeros(depth.shape[0], depth.dtype)
    cols = range(depth.shape[1] - 1, -1, -1) if reverse else range(depth.shape[1])
    for x in cols:
        cur = np.where(depth[:, x] > 0, depth[:, x], cur)
        out[:, x] = cur
    return out


def main():
    seq, tri = sys.argv[1], sys.argv[2]
    first, last, step = (int(v) for v in (sys.argv[3:6] + ["80", "499", "10"][len(sys.argv[3:6]):]))
    base = np.zeros(3)
    rules = {"one vertical neighbour": np.zeros(2), "both vertical neighbours": np.zeros(2)}
    for f in range(first, last + 1, step):
        name = f"{f:06d}.png"
        d = cv2.imread(f"{seq}/depth/{name}", cv2.IMREAD_UNCHANGED).astype(np.int64)
        cls = cv2.imread(f"{tri}/nmd_class/{name}", cv2.IMREAD_GRAYSCALE)
        lab = cv2.imread(f"{seq}/gt/nmd/{name}", cv2.IMREAD_UNCHANGED)
        nmd = d == 0
        pred, truth = (cls == 1) & nmd, (lab == 1) & nmd
        base += [(pred & truth).sum(), (pred & ~truth).sum(), (~pred & truth).sum()]
        z_right, z_left = fill_along_rows(d, True), fill_along_rows(d, False)
        up, down = np.zeros_like(d), np.zeros_like(d)
        up[1:], down[:-1] = d[:-1], d[1:]

        def occluder(nb):
            return (nb > 0) & (np.abs(nb - z_left) < 0.05 * z_left) & (z_right > 0) & (nb < 0.9 * z_right)

        for key, m in (("one vertical neighbour", occluder(up) | occluder(down)),
                       ("both vertical neighbours", occluder(up) & occluder(down))):
            rules[key] += [(pred & truth & m).sum(), (pred & ~truth & m).sum()]
    tp, fp, fn = base
    print(f"{seq}: as it is P {tp / (tp + fp):.3f} R {tp / (tp + fn):.3f}")
    for key, (tp_lost, fp_lost) in rules.items():
        t, p = tp - tp_lost, fp - fp_lost
        print(f"  {key} -> noise: P {t / (t + p):.3f} R {t / (tp + fn):.3f} "
              f"(true shadow lost {tp_lost:.0f}, false shadow removed {fp_lost:.0f})")


if __name__ == "__main__":
    main()
