#!/usr/bin/env bash
# Set-up (scripts/setup.sh) and then every test: ctest over the whole build.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build="${CURVEDIT_BUILD_DIR:-build}"
# Deterministic software rendering for the screenshot tests.
export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
