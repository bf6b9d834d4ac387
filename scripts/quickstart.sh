#!/usr/bin/env bash
# One-command set-up for a fresh Debian 12 machine (run as root, or with sudo available):
# installs the missing Debian packages, configures and builds tele3d, then
#   scripts/quickstart.sh demo   runs `tele3d demo` (report under results/demo/)
#   scripts/quickstart.sh test   runs the whole test suite (ctest)
# Environment: BUILD_DIR (default build), JOBS (default: number of cores),
#              TELE3D_WITH_CUDA=OFF to skip the CUDA backend even where nvcc exists.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-demo}
case $mode in demo|test|build) ;; *) echo "usage: $0 demo|test|build" >&2; exit 2 ;; esac

packages=(build-essential cmake ninja-build pkg-config git ccache
  libopencv-dev libopencv-contrib-dev libeigen3-dev libceres-dev libopenexr-dev
  nlohmann-json3-dev libcli11-dev libboost-graph-dev libgtest-dev libbenchmark-dev
  python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "quickstart: installing ${missing[*]}"
  sudo_cmd=""; [ "$(id -u)" = 0 ] || sudo_cmd=sudo
  $sudo_cmd apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

build=${BUILD_DIR:-build}
jobs=${JOBS:-$(nproc)}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DTELE3D_WITH_CUDA="${TELE3D_WITH_CUDA:-ON}"
cmake --build "$build" -j "$jobs"

case $mode in
  demo) "$build/bin/tele3d" demo --force ;;
  test) cd "$build" && ctest --output-on-failure -j "$jobs" ;;
  build) ;;
esac
