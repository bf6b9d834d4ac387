#!/usr/bin/env bash
# GPU soak sized to a time budget: a probe of 1500 frames measures the time per frame, then
# tele3d_soak runs as many frames as fit in the seconds left (at most --frames, default 100000).
#   scripts/device_soak.sh BIN_DIR SECONDS [MAX_FRAMES]   (writes soak_probe.json, soak.json to $OUT)
set -u -o pipefail
bin=${1:?usage: device_soak.sh BIN_DIR SECONDS [MAX_FRAMES]}; budget=${2:?seconds}; max=${3:-100000}
out=${OUT:-./device-out}; mkdir -p "$out"
start=$(date +%s)
"$bin/tele3d_soak" --frames 1500 --json "$out/soak_probe.json" > "$out/soak_probe.txt" 2>&1 || exit 1
ms=$(grep -o '"ms_per_frame_mean": [0-9.e+-]*' "$out/soak_probe.json" | awk '{print $2}')
left=$(( budget - ($(date +%s) - start) - 30 ))  # 30 s: generating the loop video, margin
frames=$(awk -v l="$left" -v ms="$ms" -v m="$max" 'BEGIN { n = int(l * 1000 / (ms * 1.1)); print (n < m ? n : m) }')
echo "probe: $ms ms/frame; running $frames frames in ${left}s" | tee "$out/soak_plan.txt"
"$bin/tele3d_soak" --frames "$frames" --json "$out/soak.json" > "$out/soak.txt" 2>&1
