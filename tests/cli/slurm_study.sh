#!/usr/bin/env bash
# rad study on a real Slurm: brings up munge, slurmctld and slurmd from Debian's packages for one
# node (this machine), with their own configuration, keys and state in the scratch folder, inside
# a private network namespace whose only interface is loopback; submits the tiny study as a
# three-task job array through scripts/slurm/study_array.sh (three shards, one CPU each); checks
# that the shared folder's study.json equals a single-process run with two jobs. Stops every
# daemon on the way out. Exit 77 (CTest: skipped) with the reason when Slurm cannot come up here.
# usage: slurm_study.sh RAD SCRATCH_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
study=$here/data/tiny_study.yaml
skip() {
  echo "SKIPPED: $*" >&2
  exit 77
}

# Re-enter in a network namespace of our own: the daemons bind every address they see, and there
# they see only loopback. 127.0.0.2 is there because getaddrinfo(AI_ADDRCONFIG), which slurmctld
# uses to bind, finds no IPv4 address when 127.0.0.1 is the only one.
if [ -z "${RAD_SLURM_NETNS:-}" ]; then
  for tool in munged mungekey slurmctld slurmd sbatch sinfo scontrol unshare ip; do
    command -v "$tool" >/dev/null || skip "'$tool' is not installed (scripts/setup.sh installs slurmctld, slurmd, slurm-client and munge)"
  done
  unshare -n true 2>/dev/null || skip "cannot make a private network namespace (unshare -n needs root)"
  RAD_SLURM_NETNS=1 exec unshare -n "$0" "$@"
fi
ip link set lo up
ip addr add 127.0.0.2/32 dev lo

# shellcheck source=cli_lib.sh
source "$here/cli_lib.sh"
cli_setup "$@"
scratch=$PWD
# munged wants its socket's folder reachable by everyone and its key readable by its user only.
d=$scratch/slurm
mkdir -p "$d/state" "$d/spool"
chmod 755 "$scratch" "$d"
export SLURM_CONF=$d/slurm.conf

pids=()
stop_all() {
  scontrol shutdown >/dev/null 2>&1 || true
  [ -f "$d/munged.pid" ] && kill "$(cat "$d/munged.pid")" 2>/dev/null
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap stop_all EXIT

mungekey --create --keyfile="$d/munge.key" >/dev/null 2>&1 || skip "mungekey could not create a key"
chmod 600 "$d/munge.key"
munged --socket="$d/munge.sock" --key-file="$d/munge.key" --pid-file="$d/munged.pid" \
  --log-file="$d/munged.log" --seed-file="$d/munged.seed" 2>"$d/munged.err" ||
  skip "munged did not start: $(cat "$d/munged.err")"

host=$(hostname -s)
cat >"$SLURM_CONF" <<EOF
# One node, this machine, for rad's test; every path inside $d.
ClusterName=radtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=26817
SlurmdPort=26818
CommunicationParameters=NoInAddrAny
AuthType=auth/munge
AuthInfo=socket=$d/munge.sock
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/slurmctld.log
SlurmdLogFile=$d/slurmd.log
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=rad Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -f "$SLURM_CONF" >"$d/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$d/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 1 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o %T 2>/dev/null | grep -q idle ||
  skip "the Slurm node did not come up in 30 s: $(tail -n 3 "$d/slurmctld.log" "$d/slurmd.log" 2>&1 | tr '\n' ' ')"

# The reference: one process, two jobs.
[ "$(exit_code "$rad" study "$study" --out single --jobs 2 --quiet)" = 0 ] ||
  { cat err.txt; fail "the single-process study"; }

# The array: three tasks on one CPU each, into one folder, as a cluster user would submit it.
cd "$repo"
RAD=$rad timeout 600 sbatch --wait --array=1-3 --cpus-per-task=1 --output="$d/task-%a.log" \
  scripts/slurm/study_array.sh "$study" "$scratch/array" >"$scratch/sbatch.txt" 2>&1 ||
  { cat "$scratch/sbatch.txt" "$d"/task-*.log; fail "the job array did not finish cleanly"; }
cd "$scratch"
grep -q "Submitted batch job" sbatch.txt || fail "sbatch: $(cat sbatch.txt)"
[ "$(ls "$d"/task-*.log | wc -l)" = 3 ] || fail "expected three task logs: $(ls "$d")"
[ "$(find array -name dialogue.jsonl | wc -l)" = 4 ] || fail "the array did not run every trial once"
test -s array/study.json || fail "no study.json after the array: $(cat "$d"/task-*.log)"
cmp -s single/study.json array/study.json ||
  fail "the array's study.json differs from the single-process run's"
test -s array/report.md || fail "no report.md after the array"
echo "slurm_study.sh: all checks passed"
