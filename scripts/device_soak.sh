#!/usr/bin/env bash
# GPU soak sized to a time budget: a probe of 1000 frames measures the time per frame, then
# tele3d_soak runs as many frames as fit in the seconds left (at most MAX_FRAMES, default 100000).
# With SIZES (e.g. "640x480 320x240"), each size is probed in turn and the first one at which
# MAX_FRAMES fit is run; when none fits, the first size runs as many frames as fit.
#   scripts/device_soak.sh BIN_DIR SECONDS [MAX_FRAMES] [SIZES]
#   (writes soak_probe_WxH.json, soak_plan.txt, soak.json to $OUT)
set -u -o pipefail
bin=${1:?usage: device_soak.sh BIN_DIR SECONDS [MAX_FRAMES] [SIZES]}; budget=${2:?seconds}
max=${3:-100000}; sizes=${4:-640x480}
out=${OUT:-./device-out}; mkdir -p "$out"
start=$(date +%s)
fits() {  # frames that fit in the seconds left at $1 ms per frame (10 % and 30 s of margin)
  local left=$(( budget - ($(date +%s) - start) - 30 ))
  awk -v l="$left" -v ms="$1" -v m="$max" 'BEGIN { n = int(l * 1000 / (ms * 1.1)); n = n < 0 ? 0 : n; print (n < m ? n : m) }'
}
choice=""; frames=0
for s in $sizes; do
  w=${s%x*}; h=${s#*x}
  "$bin/tele3d_soak" --frames 1000 --width "$w" --height "$h" --json "$out/soak_probe_$s.json" \
    > "$out/soak_probe_$s.txt" 2>&1 || exit 1
  ms=$(grep -o '"ms_per_frame_mean": [0-9.e+-]*' "$out/soak_probe_$s.json" | awk '{print $2}')
  n=$(fits "$ms")
  echo "probe $s: $ms ms/frame, $n frames fit" | tee -a "$out/soak_plan.txt"
  [ -z "$choice" ] && { choice=$s; frames=$n; }  # the first size, if none fits MAX_FRAMES
  [ "$n" -ge "$max" ] && { choice=$s; frames=$n; break; }
done
w=${choice%x*}; h=${choice#*x}
echo "running $frames frames at $choice" | tee -a "$out/soak_plan.txt"
"$bin/tele3d_soak" --frames "$frames" --width "$w" --height "$h" --json "$out/soak.json" > "$out/soak.txt" 2>&1
