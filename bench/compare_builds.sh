#!/usr/bin/env bash
# Runs the same benchmarks of several tadell_bench binaries (e.g. two builds, or
# one build before and after a change) in one session, interleaved: each
# repetition runs every binary once, in turn, so a change of the machine's load
# hits them alike. Prints the median items/s (M steps/s for the rollouts) per
# benchmark and binary (docs/performance.md, "Kernels").
#
#   bench/compare_builds.sh [-n REPS] [-f FILTER] [-t MIN_TIME] NAME=BINARY ...
#
# Defaults: 7 repetitions, FILTER 'BM_Rollouts/[a-z]+/score:1(/kernel:.*)?$',
# --benchmark_min_time 0.2. A benchmark a binary lacks is left blank. Extra
# environment (TADELL_KERNEL=...) goes before the command as usual and applies
# to every binary.
set -euo pipefail
REPS=7
FILTER='BM_Rollouts/[a-z]+/score:1(/kernel:.*)?$'
MIN_TIME=0.2
while getopts "n:f:t:" opt; do
  case $opt in
    n) REPS=$OPTARG ;;
    f) FILTER=$OPTARG ;;
    t) MIN_TIME=$OPTARG ;;
    *) sed -n '2,14p' "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || { sed -n '2,14p' "$0"; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for ((r = 0; r < REPS; ++r)); do
  for spec in "$@"; do
    name=${spec%%=*}; bin=${spec#*=}
    "$bin" --benchmark_filter="$FILTER" --benchmark_min_time="$MIN_TIME" \
      --benchmark_format=json > "$out/$name.$r.json" 2> /dev/null
  done
  echo "compare_builds: repetition $((r + 1)) of $REPS done" >&2
done
PY=python3
[ -x /usr/bin/python3 ] && PY=/usr/bin/python3
"$PY" - "$out" "$@" <<'EOF'
import glob, json, statistics, sys
out, specs = sys.argv[1], sys.argv[2:]
names = [s.split("=", 1)[0] for s in specs]
rates, order = {}, []
for name in names:
    for path in sorted(glob.glob(f"{out}/{name}.*.json")):
        for b in json.load(open(path))["benchmarks"]:
            if b["name"] not in order:
                order.append(b["name"])
            rates.setdefault((b["name"], name), []).append(b["items_per_second"] / 1e6)
print("| benchmark | " + " | ".join(names) + " |")
print("|---|" + "---|" * len(names))
for bench in order:
    cells = []
    for name in names:
        v = rates.get((bench, name))
        cells.append(f"{statistics.median(v):.1f}" if v else "")
    print(f"| {bench} | " + " | ".join(cells) + " |")
EOF
