#!/usr/bin/env bash
# Smoke test of the real window under Xvfb: opens the GLFW window on an example, drags control
# point 2 by (+40, -30) pixels with real X input events (xdotool, through the XTEST extension:
# X server -> GLFW's event path -> ImGui's GLFW backend -> the canvas), saves with Ctrl+S, quits
# with Ctrl+Q, and checks the saved document. It also captures the window (import -window root)
# and compares its canvas with `curvedit render` of the same document at the same size.
# Usage: smoke_xvfb.sh CURVEDIT EXAMPLE.json OUTDIR      (exit 77: skipped, tools missing)
set -u
BIN=$1 EXAMPLE=$2 OUT=$3
W=1280 H=800  # the window; the screen is larger, so that it opens at this size
SW=1400 SH=900
. "$(dirname "$0")/xvfb_prologue.sh"
xvfb_prologue "$OUT" compare

if [ "${1:-}" != "--inside" ] && [ "${SMOKE_INSIDE:-}" != 1 ]; then
    DOC="$OUT/smoke.json"
    cp "$EXAMPLE" "$DOC"
    rm -f "$OUT"/.smoke.json.recovery "$OUT"/window_*.png
    "$BIN" render "$DOC" -o "$OUT/render.png" --size ${W}x${H} --print-handles > "$OUT/handles_before.txt" || exit 1
    SMOKE_INSIDE=1 timeout 120 xvfb-run -a -s "-screen 0 ${SW}x${SH}x24" "$0" "$BIN" "$DOC" "$OUT"
    status=$?
    [ "$status" = 0 ] || { echo "FAIL: the session under Xvfb failed ($status)"; cat "$OUT/app.log"; exit 1; }

    # The drag moved point 2 by (+40, -30) px = (+40, +30) / zoom document units (y is up).
    read -r ZOOM < <(awk '/^zoom /{print $2}' "$OUT/handles_before.txt")
    read -r X0 Y0 < <(awk '/^curve 0 point 2 /{print $9, $10}' "$OUT/handles_before.txt")
    "$BIN" render "$DOC" -o "$OUT/render_after.png" --size ${W}x${H} --print-handles > "$OUT/handles_after.txt" || exit 1
    read -r X1 Y1 < <(awk '/^curve 0 point 2 /{print $9, $10}' "$OUT/handles_after.txt")
    echo "point 2: ($X0, $Y0) -> ($X1, $Y1) at zoom $ZOOM"
    awk -v x0="$X0" -v y0="$Y0" -v x1="$X1" -v y1="$Y1" -v z="$ZOOM" 'BEGIN {
        dx = (x1 - x0) * z; dy = (y1 - y0) * z;
        printf "moved by (%.3f, %.3f) px on screen, expected (40, 30)\n", dx, dy;
        # One pixel of slack: X delivers whole-pixel pointer positions.
        exit !((dx - 40) ^ 2 < 1 && (dy - 30) ^ 2 < 1) }' || { echo "FAIL: the drag did not move the point by (+40, -30) px"; exit 1; }
    # Every other point is where it was, in document units (the view refits: screen positions may not be).
    others() { grep '^curve' "$1" | grep -v '^curve 0 point 2 ' | awk '{print $2, $4, $9, $10}'; }
    diff <(others "$OUT/handles_before.txt") <(others "$OUT/handles_after.txt") \
        || { echo "FAIL: other points moved too"; exit 1; }

    # The window shows what `curvedit render` draws: same layout, same canvas pixels.
    # The canvas rectangle as `curvedit render --print-handles` reports it (panels excluded).
    crop=$(awk '/^canvas /{printf "%dx%d+%d+%d", $4 - $2, $5 - $3, $2, $3}' "$OUT/handles_before.txt")
    convert "$OUT/window_before.png" -alpha off -crop $crop +repage "$OUT/canvas_window.png"
    convert "$OUT/render.png" -alpha off -crop $crop +repage "$OUT/canvas_render.png"
    differing=$(compare -metric AE -fuzz 1% "$OUT/canvas_window.png" "$OUT/canvas_render.png" "$OUT/canvas_diff.png" 2>&1)
    echo "window canvas ($crop) vs curvedit render: $differing pixels differ by more than 1%"
    [ "${differing%%.*}" -le 50 ] 2>/dev/null || { echo "FAIL: the window's canvas does not look like curvedit render's"; exit 1; }
    echo "smoke_xvfb: passed"
    exit 0
fi

# ---- inside Xvfb ---------------------------------------------------------------------------
. "$(dirname "$0")/x_input.sh"
DOC=$2
APP=""
trap '[ -n "$APP" ] && kill $APP 2> /dev/null' EXIT
start_curvedit "$OUT/app.log" "$DOC"
xdotool getwindowgeometry "$WID" > "$OUT/geometry.txt"
xdotool mousemove $((W - 1)) $((H - 1))  # park the pointer on the status bar: nothing hovered
sleep 2
import -window root "$OUT/window_before.png"

press_and_drag "$OUT/handles_before.txt" 0 2 40 -30 || exit 1
sleep 0.3
xdotool mouseup 1
sleep 0.5
import -window root "$OUT/window_dragged.png"
xdotool key ctrl+s
sleep 1
import -window root "$OUT/window_saved.png"
xdotool key ctrl+q
for _ in $(seq 50); do kill -0 $APP 2> /dev/null || break; sleep 0.1; done
if kill -0 $APP 2> /dev/null; then echo "FAIL: Ctrl+Q did not quit"; exit 1; fi
wait $APP
code=$?
trap - EXIT
[ "$code" = 0 ] || { echo "FAIL: curvedit exited with $code"; exit 1; }
exit 0
