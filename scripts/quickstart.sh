#!/usr/bin/env bash
# Quick start: install what is missing, build (Release) and run the
# spring-mass-damper experiment. Extra arguments go to `tadell run`
# (e.g. `scripts/quickstart.sh trials=2`). Set CONFIG to run another config.
set -euo pipefail
cd "$(dirname "$0")/.."

CONFIG=${CONFIG:-configs/sm.yaml}
JOBS=${JOBS:-$(nproc)}

scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$JOBS" --target tadell
build/tadell run "$CONFIG" "$@"
