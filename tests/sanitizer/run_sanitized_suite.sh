#!/usr/bin/env bash
# Builds the tests with -fsanitize=address,undefined in build-asan (-O1, no bench) and runs
# the suite there. Any sanitizer report fails its test: halt_on_error, and UBSan does not
# recover. Tests that measure memory skip themselves under AddressSanitizer.
set -euo pipefail
cd "$(dirname "$0")/../.."
jobs=${1:-$(nproc)}
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g1 -DNDEBUG" \
  -DINKFLOW_BUILD_TESTS=ON -DINKFLOW_BUILD_BENCH=OFF -DINKFLOW_SANITIZE=ON >/dev/null
cmake --build build-asan -j"$jobs"
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0
# Everything runs 2-3 times slower under the sanitizers.
ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 1200
