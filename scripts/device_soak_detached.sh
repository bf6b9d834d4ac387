#!/usr/bin/env bash
# A soak longer than one device call (at most 10 minutes each): `start` launches tele3d_soak
# detached (setsid, from a copy of BIN_DIR under /tmp/t3d_soak) and returns at once; `wait SECONDS`
# waits up to SECONDS for it and copies its log, and its JSON once it is done, to $OUT. Call `wait`
# again in the following device calls; the process lives only while the machine stays warm, so
# make those calls back to back. (The 100,000-frame GPU soak of 6144a11 ran like this.)
#   scripts/device_soak_detached.sh start BIN_DIR [tele3d_soak options, e.g. --frames 100000]
#   scripts/device_soak_detached.sh wait SECONDS
# Exit status of `wait`: 0 done (soak.json written), 75 still running, 1 no soak or it failed.
set -u -o pipefail
dir=/tmp/t3d_soak
out=${OUT:-./device-out}; mkdir -p "$out"
case ${1:-} in
  start)
    bin=${2:?usage: device_soak_detached.sh start BIN_DIR [options]}; shift 2
    rm -rf "$dir" && mkdir -p "$dir" && cp -r "$bin" "$dir/bin" || exit 1
    date +%s > "$dir/start"
    setsid nohup "$dir/bin/tele3d_soak" "$@" --json "$dir/soak.json" > "$dir/soak.txt" 2>&1 < /dev/null &
    echo $! > "$dir/pid"
    echo "soak started (pid $(cat "$dir/pid")), log $dir/soak.txt" ;;
  wait)
    secs=${2:?usage: device_soak_detached.sh wait SECONDS}
    [ -f "$dir/pid" ] || { echo "no soak started in $dir"; exit 1; }
    t0=$(date +%s)
    while kill -0 "$(cat "$dir/pid")" 2>/dev/null && [ $(( $(date +%s) - t0 )) -lt "$secs" ]; do sleep 2; done
    cp "$dir/soak.txt" "$out/" 2>/dev/null
    echo "$(( $(date +%s) - $(cat "$dir/start") )) s since start; $(tail -n 1 "$dir/soak.txt")"
    if [ -f "$dir/soak.json" ]; then cp "$dir/soak.json" "$out/"; exit 0; fi
    kill -0 "$(cat "$dir/pid")" 2>/dev/null && exit 75
    echo "the soak ended without its JSON"; exit 1 ;;
  *) echo "usage: device_soak_detached.sh start BIN_DIR [options] | wait SECONDS"; exit 2 ;;
esac
