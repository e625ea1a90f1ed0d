#!/usr/bin/env bash
# Reruns the supervised variant (docs/supervised.md): the four data-set
# configs (school, landmine, synthetic regression and classification), our
# ELLA on the public ELLA implementation's landmine protocol, and the two
# noise sweeps of the synthetic regression tasks; checks each run of a data
# set (school, landmine, landmine_ella) against an independent
# re-computation from its data (scripts/check_supervised.py); then writes
# the tables and figures. Installs what is missing and builds (Release) first.
#
#   scripts/reproduce_supervised.sh [--out DIR] [--threads N]
#
# Results go to DIR/<config name>/ and DIR/synthetic_noise_*/ (default
# results/supervised/), the tables to DIR/tables.md and the figures to
# DIR/plots/. A DIR/<name>/ that holds a tadell run (its meta.json, or a
# sweep's sweep.json) is removed first (rm -rf): this script regenerates
# those directories by name. supervised.csv is gzip-compressed and the
# saved models (models/, tens of MB) and units/ are removed once checked, so
# the directory is small enough to commit; scripts/recreate_models.sh DIR/<name>
# brings the models back (a rerun, required to equal the run byte for byte)
# and checks them.
set -euo pipefail
cd "$(dirname "$0")/.."

OUT=results/supervised
THREADS=$(nproc)
while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT=$2; shift 2 ;;
    --threads) THREADS=$2; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "reproduce_supervised.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target tadell
PYTHON=python3
if [ -x /usr/bin/python3 ]; then PYTHON=/usr/bin/python3; fi

fresh() {  # removes a directory this script wrote before
  if [ -f "$1/meta.json" ] || [ -f "$1/sweep.json" ]; then rm -rf "$1"; fi
}
compact() {  # keeps a run small: compressed table, no models or units
  if [ -f "$1/supervised.csv" ]; then gzip -9 -n -f "$1/supervised.csv"; fi
  rm -rf "$1/models" "$1/units" "$1/shards"
}

start=$(date +%s)
for c in school landmine synthetic_regression synthetic_classification landmine_ella; do
  dir=$OUT/$c
  fresh "$dir"
  t0=$(date +%s)
  build/tadell run "configs/$c.yaml" --out "$dir" --threads "$THREADS"
  echo "reproduce_supervised.sh: $c took $(( $(date +%s) - t0 )) s"
  case "$c" in synthetic_*) ;; *) "$PYTHON" scripts/check_supervised.py "$dir" ;; esac
  if [ "$c" = landmine_ella ]; then "$PYTHON" scripts/ella_reference.py "$dir"; fi
  compact "$dir"
done

# Recovery of the true models as the noise grows (synthetic regression).
sweep() {
  local name=$1
  shift
  fresh "$OUT/$name"
  build/tadell sweep configs/synthetic_regression.yaml "experiments=[learning, zero_shot]" \
    "$@" --out "$OUT/$name" --threads "$THREADS"
  # A point keeps its summary.json, config.yaml and meta.json (the tables
  # read only those); its supervised.csv comes back with the command.
  for p in "$OUT/$name"/points/*/; do compact "$p"; rm -f "$p/supervised.csv.gz"; done
}
sweep synthetic_noise_descriptor data.synthetic.descriptor_noise=0,0.03,0.1,0.3,1
sweep synthetic_noise_all "data.synthetic.noise,data.synthetic.descriptor_noise=0,0.01,0.1,0.5"

"$PYTHON" scripts/supervised_report.py "$OUT" --plots
echo "reproduce_supervised.sh: all runs took $(( $(date +%s) - start )) s"
