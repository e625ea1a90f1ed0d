#!/usr/bin/env bash
# End-to-end test of scripts/slurm/submit.sh on a real one-node Slurm cluster
# started on this machine (munged, slurmctld and slurmd, all configured, run
# and logged under a temporary directory; nothing of the system's is used but
# the installed packages).
#
#   tests/slurm/slurm_test.sh TADELL_BINARY SOURCE_DIR
#       submits configs/smoke.yaml as 2 shards plus a merge job, and checks that
#       the merged results are byte for byte those of a plain `tadell run`
#       (but for meta.json and runtime.csv's wall-time columns).
#   tests/slurm/slurm_test.sh --cluster-only
#       checks only the cluster: a trivial array job and a job that depends on it.
#
# Installs Debian's slurm-wlm and munge when missing (needs root). Stops the
# daemons it started (by their pids) and removes its directory on exit.
set -euo pipefail

log() { echo "slurm_test: $*" >&2; }
# Before the cluster exists: fail without logs to show.
die() {
  log "FAIL: $*"
  exit 1
}

cluster_only=0
if [ "${1:-}" = --cluster-only ]; then
  cluster_only=1
else
  [ $# -eq 2 ] || die "usage: $0 TADELL_BINARY SOURCE_DIR | $0 --cluster-only"
  [ -x "$1" ] || die "no tadell binary at '$1'"
  [ -d "$2" ] || die "no source directory '$2'"
  bin=$(realpath "$1")
  src=$(realpath "$2")
fi
t_start=$SECONDS

# --- packages ---------------------------------------------------------------
missing=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  [ "$(id -u)" -eq 0 ] ||
    die "Debian packages ${missing[*]} are missing; as root: apt-get update && apt-get install -y ${missing[*]}"
  log "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  { apt-get update -qq && apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null; } ||
    die "apt-get install ${missing[*]} failed"
fi
for c in munged munge slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
  command -v "$c" >/dev/null 2>&1 || die "'$c' not found after installing slurm-wlm and munge"
done
[ "$(id -u)" -eq 0 ] || die "needs root: the cluster runs its jobs as SlurmUser=root"

# --- the cluster's directory and clean-up ------------------------------------
tmp=$(mktemp -d /tmp/tadell-slurm.XXXXXX)
# munged insists that every directory above its socket be searchable by all.
chmod 711 "$tmp"
mkdir -p "$tmp"/{munge,state,spool,log,run,work}
chmod 711 "$tmp/munge"
export SLURM_CONF=$tmp/slurm.conf

daemon_pids=()  # "comm:pid" of the daemons started, in start order
job_ids=()

# True while $2 is still the process named $1 (so a recycled pid is never signalled).
is_daemon() { [ "$(cat "/proc/$2/comm" 2>/dev/null)" = "$1" ]; }

# Ends the daemons we started: SIGTERM to all, then SIGKILL to those still
# there after 10 s.
stop_daemons() {
  local entry alive
  for entry in "${daemon_pids[@]}"; do
    is_daemon "${entry%%:*}" "${entry#*:}" && { kill -TERM "${entry#*:}" 2>/dev/null || true; }
  done
  for _ in $(seq 1 100); do
    alive=()
    for entry in "${daemon_pids[@]}"; do
      is_daemon "${entry%%:*}" "${entry#*:}" && alive+=("$entry")
    done
    [ ${#alive[@]} -eq 0 ] && return 0
    sleep 0.1
  done
  for entry in "${alive[@]}"; do
    log "${entry%%:*} (pid ${entry#*:}) ignored SIGTERM; sending SIGKILL"
    kill -KILL "${entry#*:}" 2>/dev/null || true
  done
}

cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  set +e
  if [ ${#job_ids[@]} -gt 0 ] && [ -n "$(squeue -h -o %i 2>/dev/null)" ]; then
    log "cancelling jobs still in the queue"
    scancel "${job_ids[@]}" 2>/dev/null || true
    for _ in $(seq 1 50); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  [ ${#daemon_pids[@]} -eq 0 ] || stop_daemons
  rm -rf "$tmp"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

show_logs() {
  local f
  for f in "$tmp"/log/*.log "$tmp/munge/munged.log" "$tmp"/work/*.out "${out_dir:-/nonexistent}"/slurm/*.out; do
    [ -f "$f" ] || continue
    echo "----- ${f#"$tmp"/} (last 100 lines) -----" >&2
    tail -n 100 "$f" >&2
  done
  if [ -f "$SLURM_CONF" ]; then
    echo "----- squeue -----" >&2
    squeue 2>&1 | head -n 20 >&2 || true
  fi
}
# After the cluster is up: fail with every log there is.
fail() {
  log "FAIL: $*"
  show_logs
  exit 1
}

# Waits for a daemon's pid file and records the pid for clean-up.
wait_pid_file() {
  local name=$1 file=$2 pid comm
  for _ in $(seq 1 100); do
    if [ -s "$file" ]; then
      pid=$(cat "$file")
      # Recorded under its process name (/proc/PID/comm) for is_daemon.
      comm=$(cat "/proc/$pid/comm" 2>/dev/null) || fail "$name (pid $pid) exited right after starting"
      daemon_pids+=("$comm:$pid")
      return 0
    fi
    sleep 0.1
  done
  fail "$name wrote no pid file $file in 10 s"
}

# Two free TCP ports below the ephemeral range (nothing listens on them).
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
for _ in $(seq 1 50); do
  ctld_port=$((20000 + RANDOM % 10000))
  slurmd_port=$((ctld_port + 1))
  port_free "$ctld_port" && port_free "$slurmd_port" && break
done

host=$(hostname -s)
cpus=$(nproc)

# --- munged: its own key, socket, pid, seed and log ---------------------------
t_cluster=$SECONDS
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$tmp/munge/munge.key"
munge_socket=$tmp/munge/munge.socket
munged --socket="$munge_socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" \
  --seed-file="$tmp/munge/munged.seed" || fail "munged did not start"
wait_pid_file munged "$tmp/munge/munged.pid"
echo ok | munge -S "$munge_socket" | unmunge -S "$munge_socket" >/dev/null ||
  fail "munge round trip through $munge_socket failed"

# --- slurm.conf -------------------------------------------------------------------
cat >"$SLURM_CONF" <<EOF
# One-node test cluster of tests/slurm/slurm_test.sh.
ClusterName=tadelltest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
# A failed shard cancels the merge job rather than leaving it pending.
DependencyParameters=kill_invalid_depend
# Finished jobs stay visible to scontrol for 10 minutes (no accounting here).
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=500 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
wait_pid_file slurmctld "$tmp/run/slurmctld.pid"
slurmd -f "$SLURM_CONF" -N "$host" || fail "slurmd did not start"
wait_pid_file slurmd "$tmp/run/slurmd.pid"

state=
for _ in $(seq 1 150); do
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || fail "node $host is '${state:-unknown}', not idle, 30 s after starting the daemons"
log "cluster up in $((SECONDS - t_cluster)) s (node $host, $cpus CPUs, ports $ctld_port/$slurmd_port)"

# --- jobs ---------------------------------------------------------------------
# Waits (at most $1 s) until the queue is empty; squeue must keep answering.
wait_queue_empty() {
  local limit=$1 t0=$SECONDS errors=0 q
  while :; do
    if q=$(squeue -h -o %i 2>&1); then
      errors=0
      [ -z "$q" ] && return 0
    else
      errors=$((errors + 1))
      [ $errors -lt 10 ] || fail "squeue keeps failing: $q"
    fi
    [ $((SECONDS - t0)) -lt "$limit" ] || fail "jobs still queued after $limit s: $(squeue 2>&1)"
    sleep 0.5
  done
}

# Checks that job $1 has $2 records (array tasks), all COMPLETED.
check_completed() {
  local id=$1 want=$2 states
  states=$(scontrol -o show job "$id" | grep -o ' JobState=[A-Z_]*' | sed 's/ JobState=//') ||
    fail "scontrol show job $id failed"
  [ "$(echo "$states" | grep -c .)" -eq "$want" ] ||
    fail "job $id: expected $want records, got: ${states//$'\n'/ }"
  ! grep -qv '^COMPLETED$' <<<"$states" || fail "job $id did not complete: ${states//$'\n'/ }"
}

if [ $cluster_only -eq 1 ]; then
  out_dir=$tmp/work
  a=$(sbatch --parsable --array=0-1 --output="$tmp/work/arr-%A_%a.out" --chdir=/ \
    --wrap "echo \$SLURM_ARRAY_TASK_ID/\$SLURM_ARRAY_TASK_COUNT > $tmp/work/task-\$SLURM_ARRAY_TASK_ID") ||
    fail "sbatch of the array job failed"
  job_ids+=("${a%%;*}")
  m=$(sbatch --parsable --dependency="afterok:${a%%;*}" --kill-on-invalid-dep=yes --chdir=/ \
    --output="$tmp/work/merge-%j.out" --wrap "cat $tmp/work/task-0 $tmp/work/task-1 > $tmp/work/merged") ||
    fail "sbatch of the dependent job failed"
  job_ids+=("${m%%;*}")
  wait_queue_empty 60
  check_completed "${a%%;*}" 2
  check_completed "${m%%;*}" 1
  [ "$(cat "$tmp/work/merged")" = "$(printf '0/2\n1/2')" ] || fail "unexpected output: $(cat "$tmp/work/merged")"
  log "PASS: array job and dependent job ran ($((SECONDS - t_start)) s in all)"
  exit 0
fi

out_dir=$tmp/sharded
t_jobs=$SECONDS
# From the source directory with a relative config, as a user would; the jobs
# start in / (--chdir, passed through to both), so every path must be absolute.
ids=$(cd "$src" && TADELL_BIN=$bin TADELL_SHARDS=2 TADELL_OUT=$out_dir \
  scripts/slurm/submit.sh configs/smoke.yaml --chdir=/ --time=10) || fail "submit.sh failed"
read -r array_id merge_id <<<"$ids"
[[ "$array_id" =~ ^[0-9]+$ && "$merge_id" =~ ^[0-9]+$ ]] || fail "submit.sh printed '$ids', not two job ids"
job_ids+=("$array_id" "$merge_id")
wait_queue_empty 300
check_completed "$array_id" 2
check_completed "$merge_id" 1
log "2 shards and the merge ran in $((SECONDS - t_jobs)) s"
grep -Eq '"status"[[:space:]]*:[[:space:]]*"completed"' "$out_dir/meta.json" ||
  fail "merged meta.json does not say completed: $(cat "$out_dir/meta.json" 2>&1)"

# --- the merged results against a plain run -------------------------------------
"$bin" run "$src/configs/smoke.yaml" --out "$tmp/plain" --threads "$cpus" 2>"$tmp/work/plain.out" ||
  fail "plain tadell run failed"

# Result files relative to $1: all but meta.json, the units (units/), the
# shards' records (shards/) and the job scripts and logs (slurm/).
result_files() {
  (cd "$1" && find . -type f ! -path ./meta.json ! -path './units/*' ! -path './shards/*' ! -path './slurm/*' | sort)
}
# A CSV without its wall-time columns (those whose header names seconds).
without_seconds() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = ($i !~ /seconds/) }
           { line = ""; sep = ""
             for (i = 1; i <= NF; i++) if (keep[i]) { line = line sep $i; sep = "," }
             print line }' "$1"
}

plain_files=$(result_files "$tmp/plain")
sharded_files=$(result_files "$out_dir")
[ -n "$plain_files" ] || fail "the plain run wrote no result files"
[ "$plain_files" = "$sharded_files" ] ||
  fail "the merged run has other files than the plain run: $(diff <(echo "$plain_files") <(echo "$sharded_files"))"
n=0
while read -r f; do
  if [ "$(basename "$f")" = runtime.csv ]; then
    diff <(without_seconds "$tmp/plain/$f") <(without_seconds "$out_dir/$f") >&2 ||
      fail "$f differs (wall-time columns aside) between the merged and the plain run"
  else
    cmp "$tmp/plain/$f" "$out_dir/$f" >&2 || fail "$f differs between the merged and the plain run"
  fi
  n=$((n + 1))
done <<<"$plain_files"
log "$n result files of 2 Slurm shards + merge identical to a plain run"

# --- a sweep: 2 points x 1 trial shared out over 2 shards, against a plain sweep ---
t_jobs=$SECONDS
sweep_args=(trials=1 'experiments=[learning, zero_shot]' session_iterations=2
  evaluation.iterations=2 pg.sigma=0.4,0.5)
ids=$(cd "$src" && TADELL_BIN=$bin TADELL_SHARDS=2 TADELL_OUT=$tmp/sweep \
  scripts/slurm/submit.sh --sweep configs/smoke.yaml "${sweep_args[@]}" --chdir=/ --time=10) ||
  fail "submit.sh --sweep failed"
read -r array_id merge_id <<<"$ids"
job_ids+=("$array_id" "$merge_id")
wait_queue_empty 300
check_completed "$array_id" 2
check_completed "$merge_id" 1
log "a sweep's 2 shards and its merge ran in $((SECONDS - t_jobs)) s"
"$bin" sweep "$src/configs/smoke.yaml" "${sweep_args[@]}" --out "$tmp/sweep_plain" \
  >"$tmp/work/sweep_plain.out" 2>&1 || fail "plain tadell sweep failed: $(cat "$tmp/work/sweep_plain.out")"
sweep_files() {
  (cd "$1" && find . -type f ! -name meta.json ! -path '*/units/*' ! -path '*/shards/*' \
    ! -path './slurm/*' | sort)
}
plain_files=$(sweep_files "$tmp/sweep_plain")
[ "$plain_files" = "$(sweep_files "$tmp/sweep")" ] ||
  fail "the merged sweep has other files than the plain one: $(diff <(echo "$plain_files") <(sweep_files "$tmp/sweep"))"
grep -q 'points/pg.sigma=0.5/summary.json' <<<"$plain_files" || fail "the sweep has no point pg.sigma=0.5"
m=0
while read -r f; do
  cmp "$tmp/sweep_plain/$f" "$tmp/sweep/$f" >&2 || fail "$f differs between the Slurm and the plain sweep"
  m=$((m + 1))
done <<<"$plain_files"
log "PASS: $n result files of 2 Slurm shards + merge identical to a plain run, and $m of a Slurm sweep to a plain sweep ($((SECONDS - t_start)) s in all)"
