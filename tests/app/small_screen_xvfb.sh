#!/usr/bin/env bash
# A small screen, with the real executable under Xvfb and real X input (xdotool):
#  1. on an 800x500 screen the 1280x800 window opens at 95% of the work area (760x475), so the
#     status bar is on the screen, and its canvas is what `curvedit render` draws at that size
#     (the panels' rounded corners are antialiased differently by the window's multisampling);
#  2. Tab puts the panels away (the inspector's side becomes canvas) and Tab again brings them
#     back as they were.
# Screenshots are left in OUTDIR (window_*.png).
# Usage: small_screen_xvfb.sh CURVEDIT EXAMPLE.json OUTDIR     (exit 77: skipped, tools missing)
set -u
BIN=$1 EXAMPLE=$2 OUT=$3
SW=800 SH=500 W=760 H=475
. "$(dirname "$0")/xvfb_prologue.sh"
xvfb_prologue "$OUT" compare

if [ "${SMALL_INSIDE:-}" != 1 ]; then
    rm -f "$OUT"/window_*.png "$OUT/geometry.txt"
    "$BIN" render "$EXAMPLE" -o "$OUT/render.png" --size ${W}x${H} --print-handles > "$OUT/handles.txt" || exit 1
    SMALL_INSIDE=1 timeout 120 xvfb-run -a -s "-screen 0 ${SW}x${SH}x24" "$0" "$BIN" "$EXAMPLE" "$OUT"
    status=$?
    [ "$status" = 0 ] || { echo "FAIL: the session under Xvfb failed ($status)"; cat "$OUT/app.log"; exit 1; }

    grep -q "Geometry: ${W}x${H}" "$OUT/geometry.txt" || { echo "FAIL: expected a ${W}x${H} window"; cat "$OUT/geometry.txt"; exit 1; }
    crop() { convert "$1" -alpha off -crop ${W}x${H}+0+0 +repage "$2"; }
    crop "$OUT/window_before.png" "$OUT/before.png"
    crop "$OUT/window_tab.png" "$OUT/tab.png"
    crop "$OUT/window_back.png" "$OUT/back.png"
    count() { compare -metric AE -fuzz 1% "$1" "$2" "$3" 2>&1; }
    canvas=$(awk '/^canvas /{printf "%dx%d+%d+%d", $4 - $2, $5 - $3, $2, $3}' "$OUT/handles.txt")
    convert "$OUT/before.png" -crop "$canvas" +repage "$OUT/canvas_window.png"
    convert "$OUT/render.png" -alpha off -crop "$canvas" +repage "$OUT/canvas_render.png"
    asRendered=$(count "$OUT/canvas_window.png" "$OUT/canvas_render.png" "$OUT/canvas_diff.png")
    # Without the status bar (its bottom 30 px): its notice fades on a clock of its own ("opened
    # bspline.json" is gone after 6 s, and a loaded machine takes that long), which is not what
    # Tab is about.
    above() { convert "$1" -crop ${W}x$((H - 30))+0+0 +repage "$2"; }
    for f in before tab back; do above "$OUT/$f.png" "$OUT/${f}_above.png"; done
    putAway=$(count "$OUT/before_above.png" "$OUT/tab_above.png" "$OUT/tab_diff.png")
    back=$(count "$OUT/before_above.png" "$OUT/back_above.png" "$OUT/back_diff.png")
    echo "window canvas ($canvas) vs curvedit render: $asRendered pixels differ; Tab: $putAway; Tab again: $back"
    [ "${asRendered%%.*}" -le 50 ] 2>/dev/null || { echo "FAIL: the window's canvas does not look like curvedit render's at ${W}x${H}"; exit 1; }
    # The inspector alone is 300 x 435 px of the window: most of it must change.
    [ "${putAway%%.*}" -ge 50000 ] 2>/dev/null || { echo "FAIL: Tab did not put the panels away"; exit 1; }
    [ "${back%%.*}" -le 50 ] 2>/dev/null || { echo "FAIL: Tab again did not bring the panels back as they were"; exit 1; }
    echo "small_screen_xvfb: passed"
    exit 0
fi

# ---- inside Xvfb ---------------------------------------------------------------------------
. "$(dirname "$0")/x_input.sh"
APP=""
trap '[ -n "$APP" ] && kill $APP 2> /dev/null' EXIT
start_curvedit "$OUT/app.log" "$EXAMPLE"
xdotool getwindowgeometry "$WID" > "$OUT/geometry.txt"
xdotool mousemove $((SW - 1)) $((SH - 1))  # off the window: nothing hovered, no cursor readout
sleep 1
capture_settled "$OUT/window_before.png"
xdotool key Tab
sleep 1
capture_settled "$OUT/window_tab.png"
xdotool key Tab
sleep 1
capture_settled "$OUT/window_back.png"
exit 0
