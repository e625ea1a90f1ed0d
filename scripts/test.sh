#!/usr/bin/env bash
# Install what is missing, build with warnings as errors, and run the tests:
# first the Release build and every test, then an AddressSanitizer +
# UndefinedBehaviorSanitizer build and its C++ and end-to-end tests (labels
# unit and e2e, not the Python checks, whose numbers the Release pass already
# compares). This is what CI runs (.ci/run). The builds are CMakePresets.json's
# release and asan presets.
set -euo pipefail
cd "$(dirname "$0")/.."

JOBS=${JOBS:-$(nproc)}

scripts/install-deps.sh --test

echo "== Release build, warnings as errors"
cmake --preset release
cmake --build --preset release -j"$JOBS"
ctest --preset release -j"$JOBS"

echo "== ASan + UBSan build"
# -O1 -g1: half the compile time of -O2 -g, and still line numbers in reports.
cmake --preset asan
cmake --build --preset asan -j"$JOBS"
ctest --preset asan -j"$JOBS"
