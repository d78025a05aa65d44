#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each for SECONDS (default 60):
#   fuzz/run.sh 300
# Seeds: assets/examples/*.json, fuzz/seeds/*, and every input already in tests/io/regressions.
# A crash or property violation is copied into tests/io/regressions/<target>/ (replayed by
# ctest as test_io_regressions); commit it with the fix. Exits 1 if any target found one.
set -euo pipefail
seconds="${1:-60}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CURVEDIT_FUZZ_BUILD:-$root/build-fuzz}"
jobs="${CURVEDIT_FUZZ_JOBS:-2}"

cmake -S "$root/fuzz" -B "$build" -DCMAKE_CXX_COMPILER="${CXX_FUZZ:-clang++}" >/dev/null
cmake --build "$build" -j "$jobs"

status=0
run_target() {
    local target="$1" regressions="$2"; shift 2
    local corpus="$build/corpus/$target" artifacts="$build/artifacts/$target/"
    mkdir -p "$corpus" "$artifacts" "$regressions"
    rm -f "$artifacts"*  # only what this run finds is reported below
    # Seeds are copied so that the fuzzer's growing corpus stays out of the source tree.
    for seed in "$@"; do [ -f "$seed" ] && cp -f "$seed" "$corpus/"; done
    echo "== $target for ${seconds}s"
    if ! "$build/$target" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=4096 \
            -print_final_stats=1 -artifact_prefix="$artifacts" "$corpus"; then
        status=1
    fi
    for found in "$artifacts"*; do
        [ -f "$found" ] || continue
        cp -f "$found" "$regressions/$(basename "$found")"
        echo "!! $target: $(basename "$found") saved to ${regressions#$root/}"
    done
}

shopt -s nullglob
run_target fuzz_document "$root/tests/io/regressions/document" \
    "$root"/assets/examples/*.json "$root"/fuzz/seeds/document/* "$root"/tests/io/regressions/document/*
run_target fuzz_svg_path "$root/tests/io/regressions/svg" \
    "$root"/fuzz/seeds/svg/* "$root"/tests/io/regressions/svg/*
exit "$status"
