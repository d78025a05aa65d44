#!/usr/bin/env bash
# Crash recovery end to end, with the real executable under Xvfb and real X input (xdotool):
#  1. open a copy of an example, drag control point 2 by (+40, -30) px and hold the button for
#     longer than the autosave interval (no recovery file may appear mid-drag), release, wait
#     for the autosave (at most once a second), then kill -9 at once: the document on disk is
#     untouched and the recovery file holds the edit;
#  2. start again on the same file: curvedit announces the recovery offer on stderr and shows the
#     dialog; kill -9 again without answering: the recovery file must survive (no decision yet);
#  3. start a third time, accept with Enter (the dialog's default: Recover), save with Ctrl+S and
#     quit with Ctrl+Q: the saved document has the dragged geometry (compared through
#     `curvedit sample --count`) and the recovery file is gone.
# Screenshots of each step are left in OUTDIR (window_*.png).
# Usage: recovery_xvfb.sh CURVEDIT EXAMPLE.json OUTDIR     (exit 77: skipped, tools missing)
set -u
BIN=$1 EXAMPLE=$2 OUT=$3
W=1280 H=800  # the window; the screen is larger, so that it opens at this size
SW=1400 SH=900
. "$(dirname "$0")/xvfb_prologue.sh"
xvfb_prologue "$OUT"
DOC="$OUT/recover.json"
RECOVERY="$OUT/.recover.json.recovery"

if [ "${RECOVERY_INSIDE:-}" != 1 ]; then
    rm -rf "$OUT/state" "$RECOVERY" "$OUT"/window_*.png "$OUT"/app*.log
    cp "$EXAMPLE" "$DOC"
    "$BIN" render "$DOC" -o "$OUT/render.png" --size ${W}x${H} --print-handles > "$OUT/handles_before.txt" || exit 1
    rerun_under_xvfb "$0" 240 RECOVERY_INSIDE "$BIN" "$EXAMPLE" "$OUT"

    # The saved document is the recovered one: the kept copy of the recovery file is a document
    # too, and both sample to the same text; the example itself samples differently.
    "$BIN" sample "$DOC" --count 64 > "$OUT/saved.csv" || { echo "FAIL: the saved document does not load"; exit 1; }
    "$BIN" sample "$OUT/recovery_copy.json" --count 64 > "$OUT/recovery.csv" || { echo "FAIL: the recovery file does not load"; exit 1; }
    "$BIN" sample "$EXAMPLE" --count 64 > "$OUT/original.csv" || exit 1
    cmp -s "$OUT/saved.csv" "$OUT/recovery.csv" || { echo "FAIL: the saved geometry is not the recovered one"; diff "$OUT/saved.csv" "$OUT/recovery.csv" | head; exit 1; }
    if cmp -s "$OUT/saved.csv" "$OUT/original.csv"; then echo "FAIL: the saved document lost the edit"; exit 1; fi

    # And that geometry is the drag: point 2 moved by (+40, +30) / zoom document units (y is up).
    read -r ZOOM < <(awk '/^zoom /{print $2}' "$OUT/handles_before.txt")
    read -r X0 Y0 < <(awk '/^curve 0 point 2 /{print $9, $10}' "$OUT/handles_before.txt")
    "$BIN" render "$DOC" -o "$OUT/render_after.png" --size ${W}x${H} --print-handles > "$OUT/handles_after.txt" || exit 1
    read -r X1 Y1 < <(awk '/^curve 0 point 2 /{print $9, $10}' "$OUT/handles_after.txt")
    awk -v x0="$X0" -v y0="$Y0" -v x1="$X1" -v y1="$Y1" -v z="$ZOOM" 'BEGIN {
        dx = (x1 - x0) * z; dy = (y1 - y0) * z
        printf "recovered point 2 moved by (%.3f, %.3f) px, the drag was (40, 30)\n", dx, dy
        exit !((dx - 40) ^ 2 < 1 && (dy - 30) ^ 2 < 1) }' || { echo "FAIL: the recovered point is not where the drag left it"; exit 1; }
    [ ! -e "$RECOVERY" ] || { echo "FAIL: the recovery file is still there after saving"; exit 1; }
    echo "recovery_xvfb: passed"
    exit 0
fi

# ---- inside Xvfb ---------------------------------------------------------------------------
. "$(dirname "$0")/x_input.sh"
APP=""
trap '[ -n "$APP" ] && kill -9 $APP 2> /dev/null' EXIT

start() {  # start LOG: runs curvedit on DOC and waits for its window
    start_curvedit "$OUT/$1" "$DOC"
    xdotool mousemove $((W - 1)) $((H - 1))  # the pointer on the status bar: nothing hovered
    sleep 1
}
crash() {  # kill -9, as a crash or a power cut would end it
    kill -9 "$APP"
    wait "$APP" 2> /dev/null
    APP=""
}
wait_for_offer() {  # wait_for_offer LOG: the one-line announcement of the recovery dialog
    for _ in $(seq 100); do grep -q "found unsaved changes to .*recover.json" "$OUT/$1" && return 0; sleep 0.1; done
    echo "FAIL: no recovery offer on stderr ($1):"; cat "$OUT/$1"; exit 1
}

# 1. Edit, autosave, crash.
start app1.log
grep -q "unsaved changes" "$OUT/app1.log" && { echo "FAIL: a recovery was offered before any crash"; exit 1; }
press_and_drag "$OUT/handles_before.txt" 0 2 40 -30 || exit 1
sleep 2.5  # more than the autosave interval, the button still down
[ ! -e "$RECOVERY" ] || { echo "FAIL: autosave wrote in the middle of a drag"; exit 1; }
import -window root "$OUT/window_dragging.png"
xdotool mouseup 1
for _ in $(seq 100); do [ -s "$RECOVERY" ] && break; sleep 0.05; done
[ -s "$RECOVERY" ] || { echo "FAIL: no autosave within 5 s of the edit"; exit 1; }
sleep 0.2  # the rename is atomic; this only lets the log catch up
crash
cmp -s "$EXAMPLE" "$DOC" || { echo "FAIL: the document itself changed without a save"; exit 1; }
cp "$RECOVERY" "$OUT/recovery_copy.json"

# 2. The offer appears; a second crash before answering keeps the recovery file.
start app2.log
wait_for_offer app2.log
import -window root "$OUT/window_offer.png"
crash
cmp -s "$RECOVERY" "$OUT/recovery_copy.json" || { echo "FAIL: the recovery file did not survive an unanswered offer"; exit 1; }

# 3. Recover (Enter), save, quit.
start app3.log
wait_for_offer app3.log
xdotool key Return
sleep 1
import -window root "$OUT/window_recovered.png"
xdotool key ctrl+s
sleep 1
xdotool key ctrl+q
for _ in $(seq 50); do kill -0 "$APP" 2> /dev/null || break; sleep 0.1; done
if kill -0 "$APP" 2> /dev/null; then echo "FAIL: Ctrl+Q did not quit (unsaved changes left?)"; import -window root "$OUT/window_quit.png"; exit 1; fi
wait "$APP"
code=$?
APP=""
[ "$code" = 0 ] || { echo "FAIL: curvedit exited with $code"; cat "$OUT/app3.log"; exit 1; }
exit 0
