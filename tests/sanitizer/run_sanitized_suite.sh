#!/usr/bin/env bash
# Usage: run_sanitized_suite.sh [JOBS]   (INKFLOW_WERROR=ON makes warnings errors)
# Builds everything (tests and benchmarks) with AddressSanitizer + UndefinedBehaviorSanitizer
# in build-asan (-O1; the libraries as unity sources, which saves a quarter of the compile
# time) and runs the whole suite there. Any sanitizer report fails its test: halt_on_error,
# and UBSan does not recover. Tests that measure memory skip themselves under ASan.
set -euo pipefail
cd "$(dirname "$0")/../.."
jobs=${1:-$(nproc)}
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g1 -DNDEBUG" \
  -DINKFLOW_BUILD_TESTS=ON -DINKFLOW_BUILD_BENCH=ON -DINKFLOW_SANITIZE=ON -DCMAKE_UNITY_BUILD=ON \
  -DINKFLOW_WERROR="${INKFLOW_WERROR:-OFF}" >/dev/null
cmake --build build-asan -j"$jobs"
# malloc_context_size: 10 frames of every allocation's stack (30 by default) is enough to
# place a report, and takes a third off the allocation-heavy tests.
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:malloc_context_size=10
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0
# Everything runs 2-7 times slower under the sanitizers.
if ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 1200; then exit 0; fi
# LeakSanitizer's own tracer sometimes crashes at exit after a test passed (a fault of the
# runtime, not a finding; under ctest it can hit the GL tests several times running): those
# tests, and only when nothing else failed, run again, twice; a third time without leak
# checking (ASan and UBSan stay on), saying so.
for attempt in 1 2; do
  bash tests/sanitizer/tracer_crashes_only.sh build-asan
  echo "running the tests whose only fault was LeakSanitizer's tracer once more ($attempt of 2)"
  if ctest --test-dir build-asan --output-on-failure --rerun-failed --timeout 1200; then exit 0; fi
done
bash tests/sanitizer/tracer_crashes_only.sh build-asan
echo "LeakSanitizer's tracer crashed three times on these tests: they run once more without" \
  "leak checking (AddressSanitizer and UBSan stay on)"
ASAN_OPTIONS=${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0} \
  ctest --test-dir build-asan --output-on-failure --rerun-failed --timeout 1200
