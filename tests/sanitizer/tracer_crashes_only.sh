#!/usr/bin/env bash
# Usage: tracer_crashes_only.sh BUILD_DIR
# Exit 0 when every test that failed in BUILD_DIR's last ctest run failed only because
# LeakSanitizer's own stop-the-world tracer crashed at exit ("Tracer caught signal 11 ...
# LeakSanitizer has encountered a fatal error"), after the test itself had passed. That is
# a known intermittent fault of the sanitizer runtime (google/sanitizers#1353), not a
# finding: no leak, no memory error and no failed assertion was reported. Exit 1 when any
# failure shows anything else (or when no failure is listed).
set -euo pipefail
dir=$1/Testing/Temporary
[ -s "$dir/LastTestsFailed.log" ] || exit 1
status=0
while IFS= read -r line; do
  name=${line#*:}
  block=$(awk -v name="$name" '
    $0 ~ "^[0-9]+/[0-9]+ Test: " { inside = (substr($0, index($0, "Test: ") + 6) == name) }
    $0 ~ "^[0-9]+/[0-9]+ Testing: " { inside = 0 }
    inside { print }' "$dir/LastTest.log")
  if grep -q "LeakSanitizer has encountered a fatal error" <<<"$block" &&
     ! grep -qE "\[  FAILED  \]|ERROR: AddressSanitizer|runtime error:|detected memory leaks|Failed [0-9]+ of" <<<"$block"; then
    echo "$name: LeakSanitizer's tracer crashed at exit after the test passed (not a finding)"
  else
    echo "$name: a real failure" >&2
    status=1
  fi
done <"$dir/LastTestsFailed.log"
exit $status
