#!/usr/bin/env bash
# Submits a tadell run, sweep or tune to Slurm: an array job with one task per
# shard (`tadell run CONFIG [key=value ...] --shard I/N --out DIR`), then a
# merge job (`tadell merge DIR`) that starts only once every shard succeeded.
#
#   scripts/slurm/submit.sh [--sweep | --tune] CONFIG [key=value ...] [sbatch options ...]
#
# --sweep runs `tadell sweep` (key=v1,v2 arguments are its axes; every unit of
# every point is shared out among the shards), --tune runs `tadell tune`
# (the merge job also scores it: tune.csv, best.yaml). The arguments after
# CONFIG up to the first one starting with '-' go to tadell; the rest are
# sbatch options.
#
# Environment:
#   TADELL_SHARDS  number of shards N (default: the number of units, one each)
#   TADELL_OUT     results directory DIR (default: tadell's, results/<name>[-sweep|-tune]
#                  under the current directory); must be on a file system every
#                  node sees
#   TADELL_GRID    a grid file of axes (--grid FILE) for --sweep and --tune
#   TADELL_BIN     the tadell binary (default: build/tadell of this repository)
#
# The sbatch options (e.g. --partition=short --time=2:00:00 --cpus-per-task=4)
# go to both jobs. Each shard runs with --threads $SLURM_CPUS_PER_TASK (1 when
# unset). The two batch scripts are written to DIR/slurm/ (shard.sbatch,
# merge.sbatch) with absolute paths, so they can be resubmitted by hand; the
# job logs go there too. Prints "ARRAY_JOB_ID MERGE_JOB_ID" on stdout.
set -euo pipefail

die() {
  echo "submit.sh: $*" >&2
  exit 1
}

if [ $# -lt 1 ] || [ "$1" = -h ] || [ "$1" = --help ]; then
  sed -n '2,27p' "$0" | sed 's/^# \{0,1\}//' >&2
  [ $# -ge 1 ] && exit 0
  exit 2
fi

command=run
case "$1" in
  --sweep) command=sweep; shift ;;
  --tune) command=tune; shift ;;
esac
[ $# -ge 1 ] || die "no config file given (scripts/slurm/submit.sh --help)"

repo=$(cd "$(dirname "$0")/../.." && pwd)
[ -f "$1" ] || die "no config file '$1'"
config=$(realpath "$1")
shift
# tadell's arguments: up to the first that starts with '-'.
targs=()
while [ $# -gt 0 ] && [[ "$1" != -* ]]; do
  targs+=("$1")
  shift
done
if [ -n "${TADELL_GRID:-}" ]; then
  [ "$command" != run ] || die "TADELL_GRID is for --sweep and --tune"
  [ -f "$TADELL_GRID" ] || die "no grid file '$TADELL_GRID'"
  targs+=(--grid "$(realpath "$TADELL_GRID")")
fi

bin=$(realpath -m "${TADELL_BIN:-$repo/build/tadell}")
[ -x "$bin" ] || die "no tadell binary at $bin (build it, or set TADELL_BIN)"
command -v sbatch >/dev/null 2>&1 || die "sbatch not found: is this a Slurm login node?"

if [ "$command" = run ]; then
  # The name, as `tadell run` would use it for its default results directory.
  name=$("$bin" validate "$config" ${targs[@]+"${targs[@]}"} | sed -n 's/^name:[[:space:]]*//p' |
    head -n 1 | sed 's/[[:space:]]*#.*//; s/^["'\'']//; s/["'\'']$//') ||
    die "'tadell validate $config' failed"
  [ -n "$name" ] || die "could not read the name of $config from 'tadell validate'"
  default_out=results/$name
  units=$("$bin" units "$config" ${targs[@]+"${targs[@]}"}) || die "'tadell units $config' failed"
else
  # `tadell sweep|tune --dry-run`: "<command>: P points, U units into DIR".
  plan=$("$bin" "$command" "$config" ${targs[@]+"${targs[@]}"} --dry-run | head -n 1) ||
    die "'tadell $command $config ... --dry-run' failed"
  default_out=$(sed -n 's/^[a-z]*: [0-9]* points, [0-9]* units into //p' <<<"$plan")
  units=$(sed -n 's/^[a-z]*: [0-9]* points, \([0-9]*\) units into .*/\1/p' <<<"$plan")
  [ -n "$default_out" ] && [ -n "$units" ] || die "could not read 'tadell $command --dry-run': $plan"
fi
shards=${TADELL_SHARDS:-$units}
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || die "the number of shards must be a positive integer, got '$shards'"

out=$(realpath -m "${TADELL_OUT:-$default_out}")
mkdir -p "$out/slurm"

q() { printf '%q' "$1"; }
targs_q=
for a in ${targs[@]+"${targs[@]}"}; do targs_q+="$(q "$a") "; done
[ -n "${name:-}" ] || name=$(basename "$out")

# N is written into the script rather than taken from SLURM_ARRAY_TASK_COUNT,
# so that resubmitting one task (`sbatch --array=3 shard.sbatch`) still runs
# shard 3 of N. Arguments given to the script go to `tadell run` (e.g.
# `--resume DIR` to keep the units a failed task finished).
cat >"$out/slurm/shard.sbatch" <<EOF
#!/usr/bin/env bash
#SBATCH --job-name=tadell-$name
#SBATCH --output=$out/slurm/shard-%A_%a.out
# Written by scripts/slurm/submit.sh: shard \$SLURM_ARRAY_TASK_ID of $shards of tadell $command $config.
set -euo pipefail
: "\${SLURM_ARRAY_TASK_ID:?submit this script as an array job, e.g. sbatch --array=0-$((shards - 1))}"
resume=()
# A task Slurm requeued (node failure, preemption) keeps the units it finished.
[ "\${SLURM_RESTART_COUNT:-0}" -eq 0 ] || resume=(--resume $(q "$out"))
exec $(q "$bin") $command $(q "$config") $targs_q --shard "\$SLURM_ARRAY_TASK_ID/$shards" --out $(q "$out") \\
  --threads "\${SLURM_CPUS_PER_TASK:-1}" \${resume[@]+"\${resume[@]}"} "\$@"
EOF

cat >"$out/slurm/merge.sbatch" <<EOF
#!/usr/bin/env bash
#SBATCH --job-name=tadell-$name-merge
#SBATCH --output=$out/slurm/merge-%j.out
# Written by scripts/slurm/submit.sh: merges the $shards shards of $config.
set -euo pipefail
exec $(q "$bin") merge $(q "$out")
EOF
chmod +x "$out/slurm/shard.sbatch" "$out/slurm/merge.sbatch"

# --parsable prints "jobid" or "jobid;cluster".
array_id=$(sbatch --parsable --array="0-$((shards - 1))" "$@" "$out/slurm/shard.sbatch") ||
  die "sbatch of the array job failed"
array_id=${array_id%%;*}
# kill-on-invalid-dep: a failed shard cancels the merge instead of leaving it pending forever.
if ! merge_id=$(sbatch --parsable --dependency="afterok:$array_id" --kill-on-invalid-dep=yes "$@" \
  "$out/slurm/merge.sbatch"); then
  scancel "$array_id" || true
  die "sbatch of the merge job failed; cancelled array job $array_id"
fi
merge_id=${merge_id%%;*}

echo "submit.sh: array job $array_id ($shards shards of $config), merge job $merge_id into $out" >&2
echo "submit.sh: logs in $out/slurm/" >&2
echo "$array_id $merge_id"
