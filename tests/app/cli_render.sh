#!/usr/bin/env bash
# `curvedit render` and the top-level CLI as a user runs them: exit codes, messages, PNG sizes.
# Usage: cli_render.sh CURVEDIT EXAMPLE.json OUTDIR
set -u
BIN=$1 EXAMPLE=$2 OUT=$3
mkdir -p "$OUT"
export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Width and height of a PNG from its IHDR chunk (bytes 16..23, big-endian).
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{printf "%dx%d", $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}'; }

expect_exit() {  # expected-code description command...
    local want=$1 what=$2; shift 2
    "$@" > "$OUT/stdout.txt" 2> "$OUT/stderr.txt"
    local got=$?
    [ "$got" = "$want" ] || fail "$what: exit $got, expected $want ($(head -c 300 "$OUT/stderr.txt"))"
}

expect_exit 0 "--version" "$BIN" --version
grep -Eq '^curvedit [0-9]+\.[0-9]+\.[0-9]+$' "$OUT/stdout.txt" || fail "--version printed: $(cat "$OUT/stdout.txt")"

rm -f "$OUT/whole.png" "$OUT/canvas.png" "$OUT/hidpi.png"
expect_exit 0 "render" "$BIN" render "$EXAMPLE" -o "$OUT/whole.png" --size 640x400
[ -f "$OUT/whole.png" ] && [ "$(png_size "$OUT/whole.png")" = 640x400 ] || fail "render wrote $(png_size "$OUT/whole.png" 2>/dev/null), expected 640x400"
expect_exit 0 "render --canvas-only" "$BIN" render "$EXAMPLE" -o "$OUT/canvas.png" --size 320x200 --canvas-only
[ "$(png_size "$OUT/canvas.png")" = 320x200 ] || fail "--canvas-only wrote $(png_size "$OUT/canvas.png")"
expect_exit 0 "render --scale 2" "$BIN" render "$EXAMPLE" -o "$OUT/hidpi.png" --size 320x200 --scale 2
[ "$(png_size "$OUT/hidpi.png")" = 640x400 ] || fail "--scale 2 wrote $(png_size "$OUT/hidpi.png"), expected 640x400"
cmp -s "$OUT/whole.png" "$OUT/canvas.png" && fail "--canvas-only drew the same picture as the whole editor"

expect_exit 2 "render --size 10x10" "$BIN" render "$EXAMPLE" -o "$OUT/x.png" --size 10x10
expect_exit 2 "render --size abc" "$BIN" render "$EXAMPLE" -o "$OUT/x.png" --size abc
expect_exit 2 "render without -o" "$BIN" render "$EXAMPLE"
grep -q "^curvedit render: .*--output is required (see curvedit render --help)$" "$OUT/stderr.txt" ||
    fail "usage errors name the command in one line: $(cat "$OUT/stderr.txt")"
expect_exit 2 "render --scale -1" "$BIN" render "$EXAMPLE" -o "$OUT/x.png" --scale -1
grep -q "^curvedit render: .*not in range" "$OUT/stderr.txt" || fail "--scale -1 message: $(cat "$OUT/stderr.txt")"
[ "$(wc -l < "$OUT/stderr.txt")" = 1 ] || fail "--scale -1 message is not one line: $(cat "$OUT/stderr.txt")"
expect_exit 2 "unknown option" "$BIN" --no-such-option
expect_exit 1 "render of a missing file" "$BIN" render "$OUT/missing.json" -o "$OUT/x.png"
grep -q "missing.json" "$OUT/stderr.txt" || fail "the message does not name the file: $(cat "$OUT/stderr.txt")"
expect_exit 1 "render into a missing folder" "$BIN" render "$EXAMPLE" -o "$OUT/no/such/dir/x.png"
grep -q "nothing was written" "$OUT/stderr.txt" || fail "missing-folder message: $(cat "$OUT/stderr.txt")"
# No GL: libglvnd finds no EGL vendor, so there is no headless context: a clear message, exit 1.
expect_exit 1 "render without GL" env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json "$BIN" render "$EXAMPLE" -o "$OUT/x.png"
grep -q "no headless OpenGL" "$OUT/stderr.txt" || fail "no-GL message: $(cat "$OUT/stderr.txt")"
# No display: the window cannot open, and the message points to `curvedit render`.
expect_exit 1 "window without a display" env -u DISPLAY -u WAYLAND_DISPLAY "$BIN" "$EXAMPLE"
grep -q "curvedit render" "$OUT/stderr.txt" || fail "no-display message: $(cat "$OUT/stderr.txt")"

if [ "$failures" = 0 ]; then echo "cli_render: all checks passed"; exit 0; fi
echo "cli_render: $failures check(s) failed"; exit 1
