#!/usr/bin/env bash
# Wall time of a full experiment run (docs/performance.md):
#
#   bench/run_time.sh [CONFIG] [-- extra tadell run arguments]
#
# CONFIG defaults to configs/sm.yaml. Environment:
#   TADELL   the binary (default: build-bench/tadell, else build/tadell)
#   RUNS     number of timed runs (default 1: a full run takes a while)
#   THREADS  passed as --threads (default: nproc)
#   OUT      results directory (default: a fresh temporary directory, removed
#            afterwards, so the timed run never reuses earlier results)
# Prints /usr/bin/time -v's wall clock and peak memory for each run (bash's
# `time` when GNU time is missing), then hyperfine's summary when hyperfine
# is installed and RUNS > 1.
set -euo pipefail
cd "$(dirname "$0")/.."

CONFIG=${1:-configs/sm.yaml}
shift $(( $# > 0 ? 1 : 0 ))
[[ ${1:-} == "--" ]] && shift
EXTRA=("$@")
RUNS=${RUNS:-1}
THREADS=${THREADS:-$(nproc)}

if [[ -z ${TADELL:-} ]]; then
  for candidate in build-bench/tadell build/tadell; do
    if [[ -x $candidate ]]; then TADELL=$candidate; break; fi
  done
fi
if [[ -z ${TADELL:-} || ! -x $TADELL ]]; then
  echo "run_time.sh: no tadell binary; build one (Release) or set TADELL" >&2
  exit 2
fi
if [[ ! -f $CONFIG ]]; then
  echo "run_time.sh: no such config: $CONFIG" >&2
  exit 2
fi

TMP_OUT=""
if [[ -z ${OUT:-} ]]; then
  TMP_OUT=$(mktemp -d)
  OUT=$TMP_OUT
  trap 'rm -rf "$TMP_OUT"' EXIT
fi

echo "== $("$TADELL" --version)"
echo "== config $CONFIG, threads $THREADS, runs $RUNS, nproc $(nproc)," \
  "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
CMD=("$TADELL" run "$CONFIG" --threads "$THREADS" "${EXTRA[@]}")

for (( i = 1; i <= RUNS; ++i )); do
  rm -rf "$OUT/run"
  echo "== run $i: ${CMD[*]} --out $OUT/run"
  if [[ -x /usr/bin/time ]]; then
    /usr/bin/time -v -o "$OUT/time.log" "${CMD[@]}" --out "$OUT/run" >/dev/null
    grep -E 'Elapsed \(wall clock\)|User time|System time|Percent of CPU|Maximum resident' "$OUT/time.log" \
      | sed 's/^\s*/   /'
  else
    time "${CMD[@]}" --out "$OUT/run" >/dev/null
  fi
done

if command -v hyperfine >/dev/null && (( RUNS > 1 )); then
  echo "== hyperfine ($RUNS runs)"
  hyperfine --runs "$RUNS" --prepare "rm -rf '$OUT/hf'" \
    "$(printf '%q ' "${CMD[@]}") --out '$OUT/hf'"
fi
