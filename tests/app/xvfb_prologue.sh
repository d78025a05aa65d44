# Shared by the Xvfb tests (sourced at their start). xvfb_prologue OUT [TOOL...]: skips the test
# (exit 77) when xvfb-run, xdotool, import or another TOOL is missing, makes OUT, and gives every
# run of the editor software GL and a state directory of the test's own (recovery files, recent
# files, view preferences), so that a test never sees or leaves the user's.
xvfb_prologue() {
    local out=$1 tool
    shift
    for tool in xvfb-run xdotool import "$@"; do
        command -v "$tool" > /dev/null || { echo "SKIP: $tool is not installed (apt-get install xvfb xdotool imagemagick)"; exit 77; }
    done
    mkdir -p "$out"
    export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe XDG_STATE_HOME="$out/state"
    # Each test starts from the default view, whatever an earlier run of it left.
    rm -f "$out/state/curvedit/view.json"
}

# rerun_under_xvfb SCRIPT SECONDS INSIDE_VAR ARGS...: runs SCRIPT again with ARGS under its own
# X server (the screen SW x SH), INSIDE_VAR=1 telling it that it is inside; the test fails there
# and then when that run fails or outlasts SECONDS, with the end of the editor's logs in OUT.
rerun_under_xvfb() {
    local script=$1 seconds=$2 inside=$3 status
    shift 3
    env "$inside=1" timeout "$seconds" xvfb-run -a -s "-screen 0 ${SW}x${SH}x24" "$script" "$@"
    status=$?
    [ "$status" = 0 ] || { echo "FAIL: the session under Xvfb failed ($status)"; tail -n 5 "$OUT"/app*.log; exit 1; }
}
