#!/usr/bin/env python3
"""One-off study: would a per-pixel vote over time fix the shadow test in the static background?
(src/matting/NOTES-foreground.md, "Shadow detection", twenty-third session). numpy + OpenCV.

usage: scripts/shadow_vote_study.py SEQ TRIMAP_OUT [RADIUS [MIN_COUNT]]
  SEQ: e.g. `tele3d synth --scene actor-1 --out SEQ` (gt/nmd holds the labels)
  TRIMAP_OUT: `tele3d matte --stages trimap --in SEQ --out TRIMAP_OUT` (nmd_class/, mask/)
  RADIUS: the background is farther than RADIUS px (Chebyshev) from the previous frame's fused
    mask (default 7); MIN_COUNT: votes a pixel needs before its vote is used (default 20)

In the static background the scene does not change, only the sensor's random draws (lateral
jitter, dropouts) do, so each pixel's class could be the majority of the shadow test's classes
over the frames where that pixel was NMD and background. The vote is causal: it counts frames
0 .. t-1 (the learning frames included) and decides the NMD pixels of frame t that lie in the
background with at least MIN_COUNT votes; every other pixel keeps the test's class. Prints
shadow P / R / errors against gt/nmd over the frames after the learning frames (as `tele3d eval
masks` scores them), without and with the vote."""
import json
import sys

import cv2
import numpy as np

rd = lambda p: cv2.imread(p, cv2.IMREAD_UNCHANGED)
seq, tri = sys.argv[1], sys.argv[2]
radius = int(sys.argv[3]) if len(sys.argv) > 3 else 7
min_count = int(sys.argv[4]) if len(sys.argv) > 4 else 20
info = json.load(open(f'{seq}/sequence.json'))
learn, frames = info['background_frames'], info['frames']
H, W = info['height'], info['width']

nmd_votes = np.zeros((H, W))     # frames where the pixel was NMD and background
shadow_votes = np.zeros((H, W))  # ... of which the shadow test said shadow
tally = {'test': np.zeros(3), 'vote': np.zeros(3)}  # tp, fp, fn
background = np.ones((H, W), bool)  # frame 0 has no previous mask: all background
kernel = np.ones((2 * radius + 1, 2 * radius + 1), np.uint8)
for f in range(frames):
    name = '%06d.png' % f
    nmd = rd(f'{seq}/depth/{name}') == 0
    test = rd(f'{tri}/nmd_class/{name}') == 1
    if f >= learn:
        truth = rd(f'{seq}/gt/nmd/{name}') == 1
        use = nmd & background & (nmd_votes >= min_count)
        vote = test.copy()
        vote[use] = (shadow_votes > 0.5 * nmd_votes)[use]
        for key, pred in (('test', test), ('vote', vote)):
            tally[key] += [np.sum(pred & truth & nmd), np.sum(pred & ~truth & nmd),
                           np.sum(~pred & truth & nmd)]
    counted = nmd & background
    nmd_votes += counted
    shadow_votes += counted & test
    background = cv2.dilate((rd(f'{tri}/mask/{name}') > 0).astype(np.uint8), kernel) == 0

for key, (tp, fp, fn) in tally.items():
    print(f'{seq} {key}: P {tp / (tp + fp):.4f} R {tp / (tp + fn):.4f} errors {int(fp + fn)}')
