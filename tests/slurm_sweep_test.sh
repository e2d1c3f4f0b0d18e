#!/usr/bin/env bash
# The Slurm route for sweeps, for real: a private one-node Slurm cluster on localhost (munged,
# slurmctld, slurmd, all bound to a fresh temporary dir and free ports), the job-array script
# of docs/sweeps.md submitted with `sbatch --wait`, its shards joined with `vaultgraph merge`
# and compared with the same script run as one process (equal but for the seconds column).
# Slurm must record exactly the doc's script. Skips (exit 77) where Slurm cannot start: not
# root, or no Slurm/munge binaries; under CI (CI set) those are failures instead.
# usage: slurm_sweep_test.sh VAULTGRAPH SOURCE_DIR
set -euo pipefail
source "$(dirname "$0")/sweep_table.sh"
vg=$1 src=$2
doc=$src/docs/sweeps.md
lifetime=140  # seconds any daemon may live, even if this script is killed before its trap

skip() {
  if [ -n "${CI:-}" ] && [ "$CI" != false ]; then
    echo "FAIL: CI must run this test, but $*"; exit 1
  fi
  echo "SKIP: $*"; exit 77
}
[ "$(id -u)" -eq 0 ] || skip "the Slurm test needs root (slurmd starts jobs as their user)"
for tool in munged mungekey slurmctld slurmd sbatch sinfo scontrol scancel squeue python3; do
  command -v "$tool" > /dev/null || skip "'$tool' not found (Debian packages slurm-wlm, munge)"
done

# Nothing from a surrounding Slurm job may leak into this private cluster.
while read -r var; do unset "$var"; done < <(compgen -e | grep '^SLURM_' || true)

# The script of the "As a Slurm job array" section: its first ```sh block.
script=$(awk '/^### As a Slurm job array/ {in_section = 1; next}
              in_section && /^```sh$/ {in_block = 1; next}
              in_block && /^```$/ {exit}
              in_block {print}' "$doc")
[ -n "$script" ] || { echo "FAIL: no sh block under '### As a Slurm job array' in $doc"; exit 1; }

# A run killed before its trap leaves its folder; its daemons stop after $lifetime s anyway.
find /tmp -maxdepth 1 -name 'vaultgraph-slurm.*' -mmin +10 -exec rm -rf {} + 2> /dev/null || true
dir=$(mktemp -d /tmp/vaultgraph-slurm.XXXXXX)  # a short path: Unix sockets live in it
chmod 755 "$dir"  # munged wants its socket's directory searchable by all
export SLURM_CONF=$dir/slurm.conf

# Polls CONDITION (a command) every 0.2 s for at most SECONDS.
wait_for() {
  local seconds=$1; shift
  local deadline=$((SECONDS + seconds))
  until "$@"; do
    [ "$SECONDS" -lt "$deadline" ] || return 1
    sleep 0.2
  done
}

# The processes that carry this cluster's SLURM_CONF: daemons, job steps, jobs (not the lister).
our_pids() {
  (unset SLURM_CONF && grep -lsxzF "SLURM_CONF=$dir/slurm.conf" /proc/[0-9]*/environ | cut -d/ -f3)
}
# Stops them all, by pid: first the daemons from their pid files, then whatever is left.
teardown() {
  set +e
  scancel --full "--name=$job_name" 2> /dev/null &&
    wait_for 5 test -z "$(squeue -h --name="$job_name" -t running 2> /dev/null)"
  for daemon in slurmd slurmctld munged; do
    [ -s "$dir/$daemon.pid" ] && kill "$(cat "$dir/$daemon.pid")" 2> /dev/null
  done
  for attempt in $(seq 50); do
    pids=$(our_pids)
    [ -z "$pids" ] && break
    [ "$attempt" -eq 25 ] && kill $pids 2> /dev/null
    [ "$attempt" -eq 40 ] && kill -KILL $pids 2> /dev/null
    sleep 0.2
  done
  rm -rf "$dir"
}
job_name=vaultgraph-slurm-test-$(basename "$dir")
trap teardown EXIT

show_logs() {
  for log in "$dir"/munged.log "$dir"/slurmctld.out "$dir"/slurmd.out "$dir"/work/slurm-*.out; do
    [ -f "$log" ] && { echo "--- $log"; tail -n 25 "$log"; }
  done
}
fail() { echo "FAIL: $*"; show_logs; exit 1; }

# Two free TCP ports below the ephemeral range, so no outgoing connection takes them meanwhile.
read -r ctld_port slurmd_port < <(python3 -c '
import random, socket
ports = []
while len(ports) < 2:
    port = random.randrange(20000, 30000)
    with socket.socket() as s:
        try: s.bind(("", port))
        except OSError: continue
    if port not in ports: ports.append(port)
print(*ports)')

node_line=$(slurmd -C | head -n 1)  # NodeName=HOST CPUs=... RealMemory=..., this machine's
node=${node_line%% *}; node=${node#NodeName=}
# MinJobAge=0 keeps finished jobs (scontrol reads their script) and sbatch --wait polling every 2 s.
cat > "$SLURM_CONF" << EOF
ClusterName=vaultgraph-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
MinJobAge=0
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=10 State=UP
EOF
mkdir "$dir/state" "$dir/spool" "$dir/work" "$dir/single"
mungekey --create "--keyfile=$dir/munge.key" > /dev/null

timeout -k 5 "$lifetime" munged -F "--socket=$dir/munge.socket" "--key-file=$dir/munge.key" \
  "--pid-file=$dir/munged.pid" "--seed-file=$dir/munged.seed" > "$dir/munged.log" 2>&1 &
wait_for 10 test -S "$dir/munge.socket" || fail "munged did not start"
timeout -k 5 "$lifetime" slurmctld -D > "$dir/slurmctld.out" 2>&1 &
wait_for 20 scontrol ping > /dev/null 2>&1 || fail "slurmctld did not answer"
timeout -k 5 "$lifetime" slurmd -D > "$dir/slurmd.out" 2>&1 &
node_idle() { [ "$(sinfo -h -N -n "$node" -o %t 2> /dev/null)" = idle ]; }
wait_for 30 node_idle || fail "node $node not idle: $(sinfo -h -N -o '%N %t %E' 2>&1)"

# The doc's script, as a Slurm job array, run where its relative paths resolve.
printf '%s\n' "$script" > "$dir/sweep-array.sh"
ln -s "$src/graphs" "$dir/work/graphs"
mkdir "$dir/work/results"
export PATH=$(dirname "$vg"):$PATH
submitted=$(cd "$dir/work" && timeout 60 sbatch --parsable --wait "--job-name=$job_name" \
  ../sweep-array.sh) || fail "sbatch --wait failed (exit $?), job ${submitted:-not submitted}"
job_id=${submitted%%;*}
scontrol write batch_script "$job_id" "$dir/recorded.sh" > /dev/null ||
  fail "scontrol cannot give the script of job $job_id"
cmp -s "$dir/sweep-array.sh" "$dir/recorded.sh" || fail "Slurm ran another script than the doc's"
vaultgraph merge "$dir"/work/results/shard-*.csv --out "$dir/merged.csv" 2> /dev/null ||
  fail "vaultgraph merge failed"

# The same script as one process: one task of a one-task array is the whole sweep.
(cd "$dir/single" && ln -s "$src/graphs" graphs && mkdir results &&
  SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_COUNT=1 SLURM_CPUS_PER_TASK=2 \
    bash ../sweep-array.sh 2> /dev/null) || fail "the single-process sweep failed"
one=$dir/single/results/shard-0.csv

diff <(without_seconds "$one") <(without_seconds "$dir/merged.csv") ||
  fail "merged shards differ from one process"
tasks=$(ls "$dir"/work/results/shard-*.csv | wc -l)
rows=$(($(wc -l < "$one") - 1))
[ "$tasks" -ge 2 ] || fail "expected several array tasks, found $tasks shard(s)"
[ "$rows" -ge "$tasks" ] || fail "expected at least one row per task, found $rows rows"
failed=$(tail -n +2 "$one" | grep -vc ',ok,,[^,]*$' || true)  # ok rows: status ok, no error
[ "$failed" -eq 0 ] || fail "$failed failed row(s) in the sweep"
echo "$tasks array tasks, $rows rows, merged = one process"
echo "1 passed, 0 failed"
