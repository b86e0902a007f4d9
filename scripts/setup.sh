#!/usr/bin/env bash
# Installs the Debian 12 packages kecra needs, then configures and builds Release into build/,
# with warnings as errors (the code compiles warning-free with Debian 12's GCC; pass
# -DKECRA_WERROR=OFF for another compiler). scripts/test.sh reuses this build as it is.
# Non-interactive and idempotent; works as root (no sudo needed) or as a user with sudo.
# Usage: scripts/setup.sh [--no-build] [extra cmake -D options...]
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build=1
cmake_extra=()
for arg in "$@"; do
  case "$arg" in
    --no-build) build=0 ;;
    -h|--help) sed -n '2,6p' "$0" | sed 's/^# //'; exit 0 ;;
    *) cmake_extra+=("$arg") ;;
  esac
done

packages=(
  build-essential cmake pkg-config git ca-certificates
  libmujoco-dev libqhull-dev libmujoco-samples
  libeigen3-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  libosmesa6-dev libegl-dev libegl-mesa0
  libcurl4-openssl-dev nlohmann-json3-dev libyaml-cpp-dev libsqlite3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libfmt-dev libspdlog-dev libcli11-dev libcpp-httplib-dev
  ffmpeg
  python3-networkx graphviz sqlite3
  gnuplot-nox chromium chromium-driver python3-selenium
  clang libclang-rt-14-dev
  slurm-wlm munge
)

if [ "$(id -u)" -eq 0 ]; then sudo_cmd=(); else sudo_cmd=(sudo); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} package(s): ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} packages already installed"
fi

if [ "$build" -eq 1 ]; then
  cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release -DKECRA_WERROR=ON "${cmake_extra[@]}"
  cmake --build "$here/build" -j"$(nproc)"
fi
