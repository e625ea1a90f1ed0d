#!/usr/bin/env bash
# Quick start: install what is missing, build (Release) and run the
# spring-mass-damper experiment. Extra arguments go to `tadell run`
# (e.g. `scripts/quickstart.sh trials=2`). Set CONFIG to run another config.
# The results go to results/<name>/: run again with the same config, it
# reports the run complete; with other overrides, give `--out DIR` (or
# `--force`, which moves the old run aside to results/<name>.old-<time>).
set -euo pipefail
cd "$(dirname "$0")/.."

CONFIG=${CONFIG:-configs/sm.yaml}
JOBS=${JOBS:-$(nproc)}

scripts/install-deps.sh
# The same build/ as scripts/test.sh and the README (CMakePresets.json: release).
cmake --preset release
cmake --build --preset release -j"$JOBS" --target tadell
build/tadell run "$CONFIG" "$@"
