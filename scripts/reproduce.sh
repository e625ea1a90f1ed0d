#!/usr/bin/env bash
# Reruns the paper: every domain config (Figures 1, 3, 4 and the appendix
# studies, Figures 5-7) and the runtime study (Figure 2) at the paper's scale
# (7 trials, 40 training, 20 tuning and 40 test tasks), then draws every
# figure; then the supervised variant (scripts/reproduce_supervised.sh,
# docs/supervised.md; `--only` without `supervised`, or --trials, skips it).
# Installs what is missing and builds (Release) first.
#
#   scripts/reproduce.sh [--out DIR] [--threads N] [--only "sm cartpole ..."] [--trials N]
#
# --trials N runs the same protocol with N trials instead of each config's
# (the override trials=N; default DIR then results/paper_trialsN/), e.g.
# --trials 30 for the second verdict column of docs/reproduction.md.
#
# Results go to DIR/<domain>/, DIR/runtime/ and DIR/runtime_long/ (the
# runtime study with 78-iteration probes; default results/paper/),
# figures to DIR/plots/. Without --resume, a DIR/<domain>/ that holds a
# tadell run (its meta.json) is removed first (rm -rf): this script
# regenerates those directories by name, and `tadell run` itself never
# replaces a run. A DIR/<domain>/ that holds anything else stops the script
# (tadell refuses it). Each run is resumable: if one is interrupted, rerun
# this script with --resume to keep the units already finished. Large CSVs
# are then gzip-compressed (curves, studies and policies .csv.gz), which the
# Python scripts (plot.py, claims.py, check_summary.py) read as they are; the
# intermediate units/ are removed, so the directory is small enough to commit.
set -euo pipefail
cd "$(dirname "$0")/.."

OUT=
TRIALS=
THREADS=$(nproc)
ONLY="sm cartpole bicycle quadrotor runtime runtime_long supervised"
RESUME=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT=$2; shift 2 ;;
    --threads) THREADS=$2; shift 2 ;;
    --only) ONLY=$2; shift 2 ;;
    --resume) RESUME=1; shift ;;
    --trials) TRIALS=$2; shift 2 ;;
    -h|--help) sed -n '2,25p' "$0"; exit 0 ;;
    *) echo "reproduce.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
OVERRIDES=()
if [ -n "$TRIALS" ]; then
  case "$TRIALS" in ''|*[!0-9]*) echo "reproduce.sh: --trials needs a whole number, got '$TRIALS'" >&2; exit 2 ;; esac
  OVERRIDES=("trials=$TRIALS")
  OUT=${OUT:-results/paper_trials$TRIALS}
fi
OUT=${OUT:-results/paper}

# Expected minutes per run on 2 idle cores, 2 threads (docs/reproduction.md,
# "Rerun it"): the RL runs as measured for 0.3.0 (80 s in all, plus about
# 40 s of figures and checks, not counted here); the supervised variant with
# its checks, tables and figures estimated from 224 s measured under load for
# 0.4.0. The runtime study runs on one thread by design: measurements side by
# side disturb each other's times.
declare -A MINUTES=([sm]=0.15 [cartpole]=0.3 [bicycle]=0.1 [quadrotor]=0.4 [runtime]=0.15 [runtime_long]=0.25 [supervised]=1.5)
# `supervised` is the supervised variant, scripts/reproduce_supervised.sh
# (docs/supervised.md): at its own configs' trials, into results/supervised/
# (DIR/supervised/ with --out), not with --trials.
SUPERVISED=0
RL_RUNS=
for d in $ONLY; do
  if [ "$d" = supervised ]; then SUPERVISED=1; else RL_RUNS="$RL_RUNS $d"; fi
done
if [ -n "$TRIALS" ]; then SUPERVISED=0; fi
total=0
for d in $ONLY; do
  [ -n "${MINUTES[$d]:-}" ] || { echo "reproduce.sh: unknown run '$d'" >&2; exit 2; }
  total=$(awk -v a="$total" -v b="${MINUTES[$d]}" 'BEGIN { print a + b }')
done
scale=$(awk -v t="$THREADS" -v n="${TRIALS:-7}" 'BEGIN { print (t >= 2 ? 1 : 2) * n / 7 }')
echo "reproduce.sh: runs: $ONLY"
echo "reproduce.sh: expected run time about $(awk -v a="$total" -v s="$scale" 'BEGIN { print a * s }') min" \
     "on 2 cores with --threads $THREADS (plus the build, a few minutes the first time)"

scripts/install-deps.sh
# The same build/ as scripts/test.sh and the README (CMakePresets.json: release).
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target tadell

start=$(date +%s)
for d in $RL_RUNS; do
  dir=$OUT/$d
  threads=$THREADS
  case "$d" in runtime*) threads=1 ;; esac
  echo "reproduce.sh: $d -> $dir"
  t0=$(date +%s)
  if [ "$RESUME" = 1 ] && [ -d "$dir/units" ]; then
    build/tadell run "configs/$d.yaml" --resume "$dir" --threads "$threads"
  else
    # Only a directory tadell wrote (see the header); anything else is left
    # for tadell to refuse.
    if [ -f "$dir/meta.json" ]; then rm -rf "$dir"; fi
    build/tadell run "configs/$d.yaml" ${OVERRIDES[@]+"${OVERRIDES[@]}"} --out "$dir" --threads "$threads"
  fi
  echo "reproduce.sh: $d took $(( $(date +%s) - t0 )) s"
  # Keep the directory small: compress the large CSVs, drop the intermediate units.
  for f in curves.csv studies.csv policies.csv; do
    if [ -f "$dir/$f" ]; then gzip -9 -n -f "$dir/$f"; fi
  done
  # The per-task scores of the robust verdicts (docs/reproduction.md), kept
  # where the curves are not (results/paper_trials30/).
  case "$d" in runtime*) ;; *) python3 scripts/task_scores.py "$dir" ;; esac
  rm -rf "$dir/units" "$dir/shards"
done
echo "reproduce.sh: all runs took $(( $(date +%s) - start )) s"

if [ -n "$RL_RUNS" ]; then
  scripts/plot.py "$OUT"
  # summary.json recomputed independently from the long-format files.
  for d in $RL_RUNS; do python3 scripts/check_summary.py "$OUT/$d" | tail -1; done
fi
if [ "$SUPERVISED" = 1 ]; then
  sup_out=results/supervised
  if [ "$OUT" != results/paper ]; then sup_out=$OUT/supervised; fi
  scripts/reproduce_supervised.sh --out "$sup_out" --threads "$THREADS"
fi
echo "reproduce.sh: done; see $OUT/plots/ and docs/reproduction.md"
