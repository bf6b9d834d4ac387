#!/usr/bin/env python3
"""The thirty-first session's screen of the adaptive fusion's silhouette refinement, applied to
every fusion rule alike (numpy, OpenCV; result in src/matting/NOTES-foreground.md, "Silhouette
refinement").

    silhouette_refinement_screen.py SEQ TRIMAP_OUT BACKGROUND_FRAMES STEP

SEQ: an actor sequence with ground truth; TRIMAP_OUT: `tele3d matte --stages trimap
--silhouette-grow 0 --silhouette-shrink 0` of it (mask/, mask_color/, mask_depth/ are read; with
the refinement on, mask/ is already refined). Every STEP-th frame after the learning ones, the
fused mask, the union and the intersection of the colour and depth masks, each without and with
the refinement as mask_impl.h SilhouetteStep defines it (3 grow steps where the colour is more
than 6 levels and 5 % of the shaded background's length off the line through the background mean,
then 2 shrink steps where the largest channel difference to it is under 5 levels; 4-neighbours,
clamped at the image border); prints each F against ground-truth alpha > 0.5, pooled over the
frames. Approximation: the background mean is the plain mean of every third learning frame, not
stage 1's top Gaussian.
"""
import os
import sys

import cv2
import numpy as np

seq, out, bgn, step = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
read = lambda p: cv2.imread(p, cv2.IMREAD_UNCHANGED)
cross = cv2.getStructuringElement(cv2.MORPH_CROSS, (3, 3))


def grow(m, chroma, steps):
    for _ in range(steps):
        m = m | ((cv2.dilate(m.astype(np.uint8), cross, borderType=cv2.BORDER_REPLICATE) > 0) & chroma)
    return m


def shrink(m, plate, steps):
    for _ in range(steps):
        edge = m & ~(cv2.erode(m.astype(np.uint8), cross, borderType=cv2.BORDER_REPLICATE) > 0)
        m = m & ~(edge & plate)
    return m


names = sorted(os.listdir(f'{seq}/color'))
B = np.mean([read(f'{seq}/color/{names[k]}').astype(np.float32) for k in range(0, bgn, 3)], axis=0)
counts = {}
for t in range(bgn, len(names), step):
    a = read(f'{seq}/gt/alpha/{t:06d}.png').astype(np.float64)
    truth = a / (65535.0 if a.max() > 255 else 255.0) > 0.5
    fused = read(f'{out}/mask/{t:06d}.png') > 0
    c = read(f'{out}/mask_color/{t:06d}.png') > 0
    d = read(f'{out}/mask_depth/{t:06d}.png') > 0
    I = read(f'{seq}/color/{names[t]}').astype(np.float32)
    b = (I * B).sum(2) / np.maximum((B * B).sum(2), 1)
    off_line = np.sqrt(((I - b[..., None] * B) ** 2).sum(2))
    chroma = (off_line > 6) & (off_line > 0.05 * b * np.sqrt((B * B).sum(2)))
    plate = np.abs(I - B).max(2) < 5
    for name, m in (('adaptive', fused), ('union', c | d), ('intersection', c & d)):
        for label, mm in ((name, m), (name + ' + refinement', shrink(grow(m, chroma, 3), plate, 2))):
            k = counts.setdefault(label, [0, 0, 0])
            k[0] += int((mm & truth).sum()); k[1] += int((mm & ~truth).sum()); k[2] += int((~mm & truth).sum())
for label, (tp, fp, fn) in counts.items():
    print(f'{label}: F {2 * tp / (2 * tp + fp + fn):.4f}')
