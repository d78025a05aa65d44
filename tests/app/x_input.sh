# Shared by the Xvfb tests (sourced): real pointer input through xdotool (XTEST), as a hand
# would give it, so that the drag goes through X, GLFW, ImGui's backend and the canvas.

# press_and_drag HANDLES CURVE POINT DX DY: presses the button on a control point (its screen
# position from `curvedit render --print-handles`) and moves by (DX, DY) px in 10 steps, one
# motion event each; the button stays down (the caller releases it with `xdotool mouseup 1`).
press_and_drag() {
    local sx sy i
    read -r sx sy < <(awk -v c="$2" -v p="$3" '$1 == "curve" && $2 == c && $3 == "point" && $4 == p {printf "%.0f %.0f\n", $6, $7}' "$1")
    [ -n "$sx" ] || { echo "FAIL: no curve $2 point $3 in $1"; return 1; }
    xdotool mousemove "$sx" "$sy"
    sleep 0.5
    xdotool mousedown 1
    sleep 0.3
    for i in 1 2 3 4 5 6 7 8 9 10; do
        xdotool mousemove $((sx + $4 * i / 10)) $((sy + $5 * i / 10))
        sleep 0.05
    done
}

# start_curvedit LOG [ARGS...]: runs $BIN with ARGS, its output into LOG; sets APP (the pid) and
# WID (its window, once mapped), or ends the script when no window appears.
start_curvedit() {
    local log=$1
    shift
    "$BIN" "$@" > "$log" 2>&1 &
    APP=$!
    WID=$(timeout 30 xdotool search --sync --onlyvisible --name 'curvedit' | head -1)
    [ -n "$WID" ] || { echo "FAIL: no curvedit window appeared ($log)"; exit 1; }
}

# capture_settled FILE: the screen into FILE once it has stopped changing (two captures 0.5 s
# apart alike), up to about 10 s: a loaded machine (a parallel build, a sanitizer build) may
# take longer than a fixed pause to draw the frame after an input (under load, Tab's second
# press was captured half drawn: 611 pixels off). Callers pause after the input first, so that
# the frame before it cannot pass for settled.
capture_settled() {
    local previous="$1.previous.png" i
    import -window root "$previous"
    for i in $(seq 1 20); do
        sleep 0.5
        import -window root "$1"
        cmp -s <(convert "$1" rgba:-) <(convert "$previous" rgba:-) && { rm -f "$previous"; return 0; }
        mv "$1" "$previous"
    done
    mv "$previous" "$1"
}
