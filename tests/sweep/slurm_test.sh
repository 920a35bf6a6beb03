#!/usr/bin/env bash
# A real one-node Slurm cluster on this machine runs a sweep (tests/sweep/CMakeLists.txt): munged,
# slurmctld and slurmd started as root from a generated slurm.conf and munge key in a scratch
# directory (nothing of /etc is used or changed), `armbench sweep slurm` submits an 8-task array of
# tests/sweep/data/tiny.yaml and its merge job, and the merged table must be byte-identical to the
# local run's. Every daemon this script started is stopped by its pid on exit, whatever happens.
# Exit 77 (ctest: skipped) without root or without the slurm-wlm and munge packages.
# Usage: slurm_test.sh ARMBENCH_EXE SOURCE_DIR SCRATCH
set -uo pipefail
A=$1 SRC=$2 S=$3
tiny=$SRC/tests/sweep/data/tiny.yaml
[ "$(id -u)" = 0 ] || { echo "skipped: needs root (slurmd runs jobs as their user)"; exit 77; }
for p in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$p" >/dev/null || { echo "skipped: $p not installed (scripts/setup installs slurm-wlm, munge)"; exit 77; }
done
rm -rf "$S" && mkdir -p "$S"/{state,spool,log} && chmod 700 "$S"
pids=()
cleanup() {  # exactly the daemons started here, by pid
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; for f in "$S"/log/*; do echo "--- $f"; tail -n 15 "$f"; done; exit 1; }

# munge: its own key and socket.
dd if=/dev/urandom of="$S/munge.key" bs=1024 count=1 status=none && chmod 400 "$S/munge.key"
munged --foreground --force --socket="$S/munge.socket" --key-file="$S/munge.key" --pid-file="$S/munged.pid" \
  --seed-file="$S/munge.seed" --log-file="$S/log/munged.log" >>"$S/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$S/munge.socket" ] && break; sleep 0.1; done
[ -S "$S/munge.socket" ] || fail "munged did not start"

# slurm.conf: this host as the controller and the only node, ports away from the defaults.
host=$(hostname -s)
port=$((20000 + $$ % 20000))
cpus=$(nproc)
cat > "$S/slurm.conf" <<EOF
ClusterName=armbench-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$S/munge.socket
StateSaveLocation=$S/state
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
SlurmctldLogFile=$S/log/slurmctld.log
SlurmdLogFile=$S/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
MpiDefault=none
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=500 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$S/slurm.conf
slurmctld -D -c -f "$SLURM_CONF" >>"$S/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N "$host" -f "$SLURM_CONF" >>"$S/log/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  sinfo -h -o %T 2>/dev/null | grep -Eq '^(idle|mixed|allocated)' && break
  sleep 0.2
done
sinfo -h -o %T 2>/dev/null | grep -Eq '^(idle|mixed|allocated)' || fail "the node did not come up: $(sinfo 2>&1)"
echo "ok   one-node cluster up ($host, $cpus CPUs, port $port)"

"$A" sweep "$tiny" --out "$S/local" --jobs 2 --quiet >/dev/null || fail "local sweep"
out=$("$A" sweep slurm "$tiny" --out "$S/cluster" --tasks 8 --cpus-per-task 1 --partition test) || fail "submit: $out"
echo "ok   $out"
array=$(sed -n 's/.*array job \([0-9]*\).*/\1/p' <<<"$out") merge=$(sed -n 's/.*merge job \([0-9]*\).*/\1/p' <<<"$out")
[ -n "$array" ] && [ -n "$merge" ] || fail "no job ids in: $out"
for _ in $(seq 300); do
  [ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] || fail "jobs still queued after 60 s: $(squeue)"
logs=$(ls "$S/cluster/slurm"/task-*.log 2>/dev/null | wc -l)
[ "$logs" = 8 ] || fail "$logs task logs, expected 8"
echo "ok   8 array tasks and the merge job ran"
[ -f "$S/cluster/table.csv" ] || fail "no merged table: $(cat "$S/cluster/slurm/merge.log")"
cmp "$S/local/table.csv" "$S/cluster/table.csv" || fail "the Slurm table differs from the local one"
echo "ok   the table of the Slurm array is byte-identical to the local run's"
