#!/usr/bin/env bash
# Regenerate tests/golden/ (what the CTest test golden_smoke compares against)
# from a smoke run of the given tadell binary; builds nothing.
#   scripts/regenerate_golden.sh build/tadell
# Commit the new files together with the change that explains them.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 TADELL_BINARY" >&2; exit 2; }
bin=$(realpath "$1")
cd "$(dirname "$0")/.."
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
"$bin" run configs/smoke.yaml --out "$d/run" --threads 2
mkdir -p tests/golden
for f in summary.json curves.csv zero_shot.csv sessions.csv; do
  cp "$d/run/$f" tests/golden/$f
done
git status --short tests/golden 2>/dev/null || true
