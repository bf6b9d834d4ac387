#!/usr/bin/env python3
"""The thirtieth session's screen of the colour cast-shadow test without its depth gate at the
silhouette (numpy, OpenCV; result in src/matting/NOTES-foreground.md, "Cast shadows at the
silhouette").

    edge_shadow_screen.py SEQ TRIMAP_OUT BACKGROUND_FRAMES STEP

SEQ: an actor sequence with ground truth; TRIMAP_OUT: `tele3d matte --stages trimap` of it
(mask/, mask_color/, mask_depth/ are read). Every STEP-th frame after the learning ones, the fused
mask's pixels that the colour mask calls foreground, that lie within R px of the depth mask's edge
and outside its interior (the depth mask eroded by the 5x5 cross), and whose colour is a cast
shadow of the clean plate B (the mean of the learning frames) by the test of ColorShadowSuppress
(brightness ratio in [0.05, 0.95], relative colour distortion <= 0.1) are taken to background;
prints F of the fused mask against ground-truth alpha > 0.5 (pooled over the frames) before and
after, and how many of the pixels taken are the person's. Approximation: B is a plain mean, not
stage 1's top Gaussian.
"""
import os
import sys

import cv2
import numpy as np

seq, out, bgn, step = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
read = lambda p: cv2.imread(p, cv2.IMREAD_UNCHANGED)
plate = np.mean([read(f'{seq}/color/{i:06d}.png').astype(np.float64) for i in range(bgn)], 0)
mu2 = (plate * plate).sum(2)
radii = [None, 1, 3]
tp, fp, fn, taken = ({r: 0 for r in radii} for _ in range(4))
taken_person = {r: 0 for r in radii}
for t in range(bgn, len(os.listdir(f'{seq}/color')), step):
    colour = read(f'{seq}/color/{t:06d}.png').astype(np.float64)
    g = read(f'{seq}/gt/alpha/{t:06d}.png').astype(np.float64)
    g = g / (65535.0 if g.max() > 255 else 255.0) > 0.5
    c, d, fused = (read(f'{out}/{m}/{t:06d}.png') > 0 for m in ('mask_color', 'mask_depth', 'mask'))
    s = (colour * plate).sum(2) / np.maximum(mu2, 1)
    e2 = ((colour - s[..., None] * plate) ** 2).sum(2)
    shadow = (s >= 0.05) & (s <= 0.95) & (e2 <= 0.01 * s * s * mu2) & (mu2 > 0)
    d8 = d.astype(np.uint8)
    edge = cv2.dilate(d8, np.ones((3, 3), np.uint8)) != cv2.erode(d8, np.ones((3, 3), np.uint8))
    interior = cv2.erode(d8, cv2.getStructuringElement(cv2.MORPH_CROSS, (5, 5))) > 0
    for r in radii:
        m = fused.copy()
        if r is not None:
            near = cv2.dilate(edge.astype(np.uint8), np.ones((2 * r + 1, 2 * r + 1), np.uint8)) > 0
            flip = m & c & shadow & near & ~interior
            taken[r] += int(flip.sum())
            taken_person[r] += int((flip & g).sum())
            m &= ~flip
        tp[r] += int((m & g).sum())
        fp[r] += int((m & ~g).sum())
        fn[r] += int((~m & g).sum())
for r in radii:
    f = 2 * tp[r] / (2 * tp[r] + fp[r] + fn[r])
    label = 'fused mask' if r is None else f'ungated shadow test within {r} px'
    print(f'{seq} {label}: F {f:.5f} (fp {fp[r]}, fn {fn[r]}); taken {taken[r]}, of them the person {taken_person[r]}')
