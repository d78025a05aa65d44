#!/usr/bin/env bash
# Installs the Debian 12 packages curvedit needs (only the missing ones) and configures + builds.
# Usage: bash scripts/setup.sh   (env: CURVEDIT_BUILD_DIR=build, CURVEDIT_SANITIZE=OFF)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config git
          libglm-dev nlohmann-json3-dev libcli11-dev libstb-dev
          libglfw3-dev libimgui-dev libepoxy-dev libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
          libgtest-dev libbenchmark-dev
          xvfb xauth xdotool imagemagick clang chromium libxml2-utils inkscape)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build="${CURVEDIT_BUILD_DIR:-build}"
sanitize="${CURVEDIT_SANITIZE:-OFF}"
if [ "$sanitize" = ON ]; then
  # The sanitizer build checks the tests, not speed: -O1 with line tables compiles fastest
  # while keeping ASan's reports readable; the benchmark is left out.
  flags=(-DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" -DCURVEDIT_BUILD_BENCH=OFF)
else
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
fi
cmake -S . -B "$build" "${flags[@]}" -DCURVEDIT_SANITIZE="$sanitize" >/dev/null
cmake --build "$build" -j"$(nproc)"
