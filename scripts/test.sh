#!/usr/bin/env bash
# Install what is missing, build with warnings as errors, and run the tests:
# first the Release build, then an AddressSanitizer + UndefinedBehaviorSanitizer
# build. This is what CI runs (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."

JOBS=${JOBS:-$(nproc)}

scripts/install-deps.sh --test

echo "== Release build, warnings as errors"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTADELL_WERROR=ON
cmake --build build -j"$JOBS"
ctest --test-dir build --output-on-failure -j"$JOBS"

echo "== ASan + UBSan build"
# -O1 -g1: half the compile time of -O2 -g, and still line numbers in reports.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
  -DTADELL_WERROR=ON -DTADELL_SANITIZE=ON -DTADELL_BUILD_BENCH=OFF
cmake --build build-asan -j"$JOBS"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$JOBS"
