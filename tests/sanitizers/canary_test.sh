#!/usr/bin/env bash
# Runs the canary (canary.cpp) with each deliberate bug its sanitizer build can see (the second
# argument: asan or tsan) under the environment the test preset gives every test: each must
# stop with exit status 86 and the sanitizer's report, and the canary without a bug must
# succeed. If this fails, the sanitizer suite proves nothing.
set -uo pipefail
canary="$1"
build="$2"
failures=0
expect_report() {
  local bug="$1" number="$2" report="$3" output status
  output=$("$canary" "$bug" "$number" 2>&1)
  status=$?
  if [ "$status" -ne 86 ] || ! grep -q "$report" <<<"$output"; then
    echo "FAIL: '$bug' exited $status, expected 86 with '$report'; output:"
    echo "$output" | head -20
    failures=$((failures + 1))
  else
    echo "ok: $bug -> exit 86, $report"
  fi
}
if [ "$build" = tsan ]; then
  expect_report race 0 "data race"
else
  expect_report address 4 "heap-buffer-overflow"
  expect_report undefined 1 "signed integer overflow"
  expect_report leak 0 "detected memory leaks"
fi
if ! "$canary" none 0; then
  echo "FAIL: the canary without a bug failed"
  failures=$((failures + 1))
fi
exit "$failures"
