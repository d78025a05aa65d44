#!/usr/bin/env bash
# Test launcher of the sanitizer build: runs a test and, only when LeakSanitizer's own
# stop-the-world tracer crashed at exit ("Tracer caught signal 11 ... LeakSanitizer has encountered
# a fatal error"), runs it again, up to 3 times in all.
#
# Why: that crash is a known, load-dependent bug of the sanitizer runtime, not of the code under
# test (google/sanitizers#1353; seen in our CI on 2 of 500 tests whose bodies had passed). The leak
# check never ran in such a run, so the run proved nothing either way. Any other failure, a leak
# report included, is returned at once with its output, so real errors are never retried away.
# Usage: sanitizer_retry.sh PROGRAM [ARGS...]
set -uo pipefail
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for attempt in 1 2 3; do
  "$@" >"$log" 2>&1
  status=$?
  if [ "$status" -eq 0 ] ||
     ! grep -q "LeakSanitizer has encountered a fatal error" "$log" ||
     ! grep -q "^Tracer caught signal" "$log"; then
    cat "$log"
    exit "$status"
  fi
  echo "sanitizer_retry: attempt $attempt of 3 hit the LeakSanitizer tracer crash" >&2
done
cat "$log"
exit "$status"
