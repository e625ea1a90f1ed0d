#!/usr/bin/env bash
# The smoke run's result files equal the committed ones in tests/golden/,
# byte for byte (the CTest test golden_smoke).
#   tests/check_golden.sh GOLDEN_DIR RUN_DIR
set -uo pipefail
[ $# -eq 2 ] || { echo "usage: $0 GOLDEN_DIR RUN_DIR" >&2; exit 2; }
golden=$1 run=$2
status=0
for f in summary.json curves.csv zero_shot.csv sessions.csv; do
  if [ ! -f "$golden/$f" ]; then
    echo "golden_smoke: $golden/$f is missing"; status=1
  elif ! cmp "$golden/$f" "$run/$f"; then
    echo "golden_smoke: $run/$f differs from $golden/$f"
    diff -u "$golden/$f" "$run/$f" | head -20
    status=1
  fi
done
if [ $status -ne 0 ]; then
  echo "If the change is intended, regenerate the golden files and commit them:"
  echo "  scripts/regenerate_golden.sh build/tadell"
fi
exit $status
