#!/usr/bin/env bash
# Runs the dependency-light test and benchmark executables on a CUDA machine (no OpenCV/PCL/Ceres
# needed there) and writes their logs and JSON to $OUT (default ./device-out).
#   scripts/device_run.sh BIN_DIR [--tests-only|--bench-only] [--filter REGEX]
# BIN_DIR holds *_device_tests and tele3d_bench built on a CPU machine with CUDA on.
set -u -o pipefail
bin=${1:?usage: device_run.sh BIN_DIR [--tests-only|--bench-only] [--filter REGEX]}; shift
out=${OUT:-./device-out}; mkdir -p "$out"
run_tests=1; run_bench=1; filter='.'
while [ $# -gt 0 ]; do
  case $1 in
    --tests-only) run_bench=0 ;;
    --bench-only) run_tests=0 ;;
    --filter) filter=$2; shift ;;
  esac
  shift
done
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader | tee "$out/gpu.txt"
status=0
if [ $run_tests = 1 ]; then
  for t in "$bin"/*_device_tests; do
    name=$(basename "$t")
    echo "== $name"
    "$t" --gtest_brief=1 --gtest_output="json:$out/$name.json" >"$out/$name.log" 2>&1
    rc=$?; tail -n 3 "$out/$name.log"
    [ $rc = 0 ] || { status=1; grep -E '^\[  FAILED|Failure|error' "$out/$name.log" | head -n 20; }
  done
fi
if [ $run_bench = 1 ] && [ -x "$bin/tele3d_bench" ]; then
  echo "== tele3d_bench"
  "$bin/tele3d_bench" --benchmark_filter="$filter" --benchmark_repetitions=5 \
    --benchmark_report_aggregates_only=true --benchmark_out="$out/bench.json" \
    --benchmark_out_format=json 2>&1 | grep -E 'median|^Benchmark|^-' | tee "$out/bench.txt"
fi
exit $status
