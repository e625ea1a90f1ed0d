#!/usr/bin/env bash
# Compares two trees of run directories file by file with cmp, for checking
# that a refactor left every result byte-identical:
#   scripts/compare_runs.sh BEFORE AFTER
# BEFORE and AFTER each hold run directories of the same names (e.g. made by
# running the same configs with the old and the new binary). Skipped: meta.json
# (times, host, revision), units/ and shards/ (their format is internal and
# carries timings), plots/ and the seconds columns of runtime.csv (CPU times). Exit 1 on any
# difference, missing or extra file.
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BEFORE AFTER" >&2; exit 2; }
A=$1; B=$2; bad=0; n=0
list() { (cd "$1" && find . -type f ! -name meta.json ! -path '*/units/*' ! -path '*/shards/*' ! -path '*/plots/*' | sort); }
while read -r f; do
  n=$((n + 1))
  if [ ! -f "$B/$f" ]; then echo "missing in $B: $f"; bad=1; continue; fi
  if [ "$(basename "$f")" = runtime.csv ]; then
    cmp -s <(cut -d, -f1-3 "$A/$f") <(cut -d, -f1-3 "$B/$f") || { echo "differs (columns 1-3): $f"; bad=1; }
  else
    cmp -s "$A/$f" "$B/$f" || { echo "differs: $f"; bad=1; }
  fi
done < <(list "$A")
while read -r f; do [ -f "$A/$f" ] || { echo "only in $B: $f"; bad=1; }; done < <(list "$B")
echo "compare_runs: $n files compared, $([ $bad = 0 ] && echo all identical || echo DIFFERENCES)"
exit $bad
