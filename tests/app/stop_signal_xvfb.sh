#!/usr/bin/env bash
# A stop signal (SIGTERM, as a logout or `kill` sends) with the real executable under Xvfb:
#  1. open a copy of an example, drag control point 2 by (+40, -30) px, release and at once send
#     SIGTERM: curvedit exits with 143 (128 + 15) and says on stderr where it kept the unsaved
#     changes; the document on disk is untouched and the recovery file, marked "stoppedBy":
#     "SIGTERM", holds the dragged geometry;
#  2. start again: the offer says why the changes were left ("kept when curvedit was stopped by
#     SIGTERM"); SIGINT before answering: nothing was unsaved, so the recovery file stays as it was;
#  3. an untouched document stopped by SIGHUP: exit 129, no recovery file at all.
# Screenshots are left in OUTDIR (window_*.png).
# Usage: stop_signal_xvfb.sh CURVEDIT EXAMPLE.json OUTDIR     (exit 77: skipped, tools missing)
set -u
BIN=$1 EXAMPLE=$2 OUT=$3
W=1280 H=800
SW=1400 SH=900
. "$(dirname "$0")/xvfb_prologue.sh"
xvfb_prologue "$OUT"
DOC="$OUT/stopped.json"
RECOVERY="$OUT/.stopped.json.recovery"
CLEAN="$OUT/clean.json"

if [ "${STOP_INSIDE:-}" != 1 ]; then
    rm -rf "$OUT/state" "$RECOVERY" "$OUT/.clean.json.recovery" "$OUT"/window_*.png "$OUT"/app*.log
    cp "$EXAMPLE" "$DOC"
    cp "$EXAMPLE" "$CLEAN"
    "$BIN" render "$DOC" -o "$OUT/render.png" --size ${W}x${H} --print-handles > "$OUT/handles_before.txt" || exit 1
    rerun_under_xvfb "$0" 240 STOP_INSIDE "$BIN" "$EXAMPLE" "$OUT"
    # The recovery file is the dragged document: it samples unlike the example.
    "$BIN" sample "$OUT/recovery_copy.json" --count 64 > "$OUT/recovery.csv" || { echo "FAIL: the recovery file does not load"; exit 1; }
    "$BIN" sample "$EXAMPLE" --count 64 > "$OUT/original.csv" || exit 1
    if cmp -s "$OUT/recovery.csv" "$OUT/original.csv"; then echo "FAIL: the recovery file lost the drag"; exit 1; fi
    echo "stop_signal_xvfb: passed"
    exit 0
fi

# ---- inside Xvfb ---------------------------------------------------------------------------
. "$(dirname "$0")/x_input.sh"
APP=""
trap '[ -n "$APP" ] && kill -9 $APP 2> /dev/null' EXIT

start() {  # start LOG FILE
    start_curvedit "$OUT/$1" "$2"
    xdotool mousemove $((W - 1)) $((H - 1))
    sleep 1
}
stop_with() {  # stop_with SIGNAL EXPECTED_CODE LOG: the editor must end by itself, with that code
    kill -"$1" "$APP"
    for _ in $(seq 100); do kill -0 "$APP" 2> /dev/null || break; sleep 0.05; done
    if kill -0 "$APP" 2> /dev/null; then echo "FAIL: SIG$1 did not stop curvedit within 5 s"; exit 1; fi
    wait "$APP"
    local code=$?
    APP=""
    [ "$code" = "$2" ] || { echo "FAIL: after SIG$1 curvedit exited with $code, not $2"; cat "$OUT/$3"; exit 1; }
}

# 1. Edit, SIGTERM right away.
start app1.log "$DOC"
press_and_drag "$OUT/handles_before.txt" 0 2 40 -30 || exit 1
xdotool mouseup 1
sleep 0.3
import -window root "$OUT/window_dragged.png"
stop_with TERM 143 app1.log
grep -q "curvedit: stopped by SIGTERM; unsaved changes kept in $RECOVERY" "$OUT/app1.log" ||
    { echo "FAIL: no word on stderr of where the changes went:"; cat "$OUT/app1.log"; exit 1; }
cmp -s "$EXAMPLE" "$DOC" || { echo "FAIL: the document itself changed without a save"; exit 1; }
[ -s "$RECOVERY" ] || { echo "FAIL: no recovery file after SIGTERM"; exit 1; }
grep -q '"stoppedBy": *"SIGTERM"' "$RECOVERY" || { echo "FAIL: the recovery file does not say it was a SIGTERM"; exit 1; }
cp "$RECOVERY" "$OUT/recovery_copy.json"

# 2. The offer says why; SIGINT before answering leaves the recovery file alone.
start app2.log "$DOC"
for _ in $(seq 100); do grep -q "found unsaved changes to .*stopped.json from .* (kept when curvedit was stopped by SIGTERM)" "$OUT/app2.log" && break; sleep 0.1; done
grep -q "(kept when curvedit was stopped by SIGTERM)" "$OUT/app2.log" || { echo "FAIL: the offer does not say why:"; cat "$OUT/app2.log"; exit 1; }
import -window root "$OUT/window_offer.png"
stop_with INT 130 app2.log
grep -q "stopped by SIGINT; nothing was unsaved" "$OUT/app2.log" || { echo "FAIL: SIGINT with nothing unsaved:"; cat "$OUT/app2.log"; exit 1; }
cmp -s "$RECOVERY" "$OUT/recovery_copy.json" || { echo "FAIL: the recovery file did not survive an unanswered offer"; exit 1; }

# 3. Nothing edited: SIGHUP leaves no recovery file.
start app3.log "$CLEAN"
stop_with HUP 129 app3.log
grep -q "stopped by SIGHUP; nothing was unsaved" "$OUT/app3.log" || { echo "FAIL: SIGHUP was not handled:"; cat "$OUT/app3.log"; exit 1; }
[ ! -e "$OUT/.clean.json.recovery" ] || { echo "FAIL: a recovery file for a document with no changes"; exit 1; }
exit 0
