#!/usr/bin/env bash
# The ablation of docs/reproduction.md: TaDeLL's learning and zero-shot
# results under the first reproduction's settings (the paper's form: no
# constant feature, rho_scale 1, Gamma weighted by cost; its PG settings and
# k, mu, lambda), each single change of version 0.3.0 on its own, and the
# shipped settings, on the same tasks and random streams
# (same seed): one `tadell sweep` per domain over the variants of
# configs/ablation/<domain>.yaml, with methods pg, tadell and sinapov and
# experiments learning and zero_shot. Then prints the table
# (scripts/ablation_table.py).
#
#   scripts/ablation.sh [--out DIR] [--threads N] [--only "sm cartpole ..."]
#
# Results go to DIR/<domain>/ (default results/ablation/), each a sweep
# directory (docs/configuration.md, "tadell sweep"); a DIR/<domain>/ holding a
# sweep (its sweep.json) is removed first and regenerated. Large CSVs are
# gzip-compressed and units/ removed, so the directory can be committed.
# Builds tadell (Release) first; about 3 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=results/ablation
THREADS=$(nproc)
ONLY="sm cartpole bicycle quadrotor"
while [ $# -gt 0 ]; do
  case "$1" in
    --out) OUT=$2; shift 2 ;;
    --threads) THREADS=$2; shift 2 ;;
    --only) ONLY=$2; shift 2 ;;
    -h|--help) sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "ablation.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target tadell
start=$(date +%s)
for d in $ONLY; do
  dir=$OUT/$d
  [ -f "configs/ablation/$d.yaml" ] || { echo "ablation.sh: no configs/ablation/$d.yaml" >&2; exit 2; }
  if [ -f "$dir/sweep.json" ]; then rm -rf "$dir"; fi
  t0=$(date +%s)
  build/tadell sweep "configs/$d.yaml" --grid "configs/ablation/$d.yaml" \
    'methods=[pg, tadell, sinapov]' 'experiments=[learning, zero_shot]' \
    --out "$dir" --threads "$THREADS" >/dev/null
  echo "ablation.sh: $d took $(( $(date +%s) - t0 )) s"
  find "$dir/points" \( -name curves.csv -o -name policies.csv \) -exec gzip -9 -n -f {} +
  find "$dir/points" -depth -type d \( -name units -o -name shards \) -exec rm -rf {} +
done
echo "ablation.sh: all took $(( $(date +%s) - start )) s"
PY=python3
python3 -c 'import numpy' 2>/dev/null || PY=/usr/bin/python3
$PY scripts/ablation_table.py "$OUT"
