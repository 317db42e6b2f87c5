#!/usr/bin/env bash
# A real cluster run of the grader on one machine: starts a one-node Slurm from Debian's packages (munge,
# slurmctld and slurmd on this host), submits the class in 4 shards as a job array and the merge as a job that
# depends on it, exactly as README.md's "Past one machine: shards" says, and checks that the merged gradebook
# and results are byte-identical to those of an unsharded run.
#
#   scripts/slurm-demo.sh [--build-dir DIR] [CLASS]     (root: it starts the daemons; CLASS: submissions-sample/)
#
# Installs slurm-wlm and munge when they are missing. Everything it makes (configuration, state, outputs) is in
# a temporary folder; the daemons are stopped on exit. Prints the jobs' log tails and "slurm-demo: ok" or why not.
set -euo pipefail

repo="$(cd "$(dirname "$0")/.." && pwd)"
build_dir="$repo/build/default"
if [ "${1:-}" = "--build-dir" ]; then
  build_dir="$2"
  shift 2
fi
class="$(cd "${1:-$repo/submissions-sample}" && pwd)"
grader="$build_dir/grader/app/grader"
[ -x "$grader" ] || { echo "slurm-demo: no $grader: build it first (cmake --build --preset default)" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "slurm-demo: run it as root: it starts munged, slurmctld and slurmd" >&2; exit 2; }

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends slurm-wlm munge >/dev/null
fi

work="$(mktemp -d /tmp/slurm-demo.XXXXXX)"
chmod 755 "$work"
host="$(hostname -s)"
cleanup() {
  # Jobs first (a shutdown leaves their steps running), then the daemons.
  scancel --quiet --user=root >/dev/null 2>&1 || true
  for _ in $(seq 1 20); do
    [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
    sleep 0.5
  done
  scontrol shutdown >/dev/null 2>&1 || true
  sleep 1
  [ -f "$work/munged.pid" ] && kill "$(cat "$work/munged.pid")" 2>/dev/null || true
  pkill -f "slurmd -f $work/slurm.conf" 2>/dev/null || true
  pkill -f "slurmctld -f $work/slurm.conf" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

# munge: a key of its own, a socket in the work folder.
mkdir -p "$work/munge"
chmod 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
munged --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" --pid-file="$work/munged.pid" \
  --log-file="$work/munge/munged.log" --seed-file="$work/munge/munge.seed" --force
export MUNGE_SOCKET="$work/munge/munge.socket"

# One node, this host, every core; no cgroups (linuxproc tracking), no accounting.
mkdir -p "$work/state" "$work/spool" "$work/logs"
cpus="$(nproc)"
memory="$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)"
cat >"$work/slurm.conf" <<EOF
ClusterName=grader-demo
SlurmctldHost=$host
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/logs/slurmctld.log
SlurmdLogFile=$work/logs/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
DependencyParameters=kill_invalid_depend
SlurmctldPort=16817
SlurmdPort=16818
NodeName=$host CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=demo Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$work/slurm.conf"
slurmctld -f "$work/slurm.conf"
slurmd -f "$work/slurm.conf"
for _ in $(seq 1 60); do
  sinfo -h -o "%T" 2>/dev/null | grep -qE "^idle" && break
  sleep 1
done
sinfo -h -o "%T" | grep -qE "^idle" || { echo "slurm-demo: the node never became idle"; sinfo; cat "$work/logs/"*.log; exit 1; }
echo "slurm-demo: $(sinfo -h -o '%P %D node(s) %c CPUs %T') (Slurm $(sinfo -V | cut -d' ' -f2))"

# The README's jobs: the class in 4 shards, then the merge once they all succeeded.
cd "$work"
cat >grade-shard.sh <<EOF
#!/bin/bash
#SBATCH --job-name=grade
#SBATCH --array=1-4
#SBATCH --cpus-per-task=1
#SBATCH --output=$work/logs/grade-%a.out
"$grader" grade "$class" --shard \${SLURM_ARRAY_TASK_ID}/4 --out "$work/out-\${SLURM_ARRAY_TASK_ID}" --workers 1 -q
EOF
cat >merge.sh <<EOF
#!/bin/bash
#SBATCH --job-name=merge
#SBATCH --output=$work/logs/merge.out
"$grader" merge --out "$work/final" "$work"/out-1 "$work"/out-2 "$work"/out-3 "$work"/out-4
EOF
array="$(sbatch --parsable grade-shard.sh)"
merge="$(sbatch --parsable --dependency=afterok:"$array" merge.sh)"
echo "slurm-demo: submitted the array job $array (4 shards) and the merge $merge after it"
for _ in $(seq 1 1200); do
  queue="$(squeue -h -o '%i %r')" || { echo "slurm-demo: slurmctld stopped answering"; tail -20 "$work/logs/slurmctld.log"; exit 1; }
  [ -z "$queue" ] && break
  if grep -q DependencyNeverSatisfied <<<"$queue"; then
    echo "slurm-demo: a shard failed, so the merge can never run:"
    tail -n 5 "$work"/logs/grade-*.out
    exit 1
  fi
  sleep 1
done
[ -z "$(squeue -h -o %i)" ] || { echo "slurm-demo: the jobs did not finish in 20 minutes"; squeue; exit 1; }

# An unsharded run of the same class to hold the merge against.
"$grader" grade "$class" --out "$work/whole" --workers 2 -q >"$work/logs/whole.out" 2>&1 || true
for shard in 1 2 3 4; do
  echo "slurm-demo: shard $shard/4 (array task $array"_"$shard): $(cat "$work/out-$shard/journal.jsonl" 2>/dev/null | grep -c .) students;" \
       "$(grep -m1 "^[0-9]* submissions:" "$work/logs/grade-$shard.out" 2>/dev/null || echo "no summary in its log")"
done
echo "slurm-demo: merge (job $merge): $(tail -n 1 "$work/logs/merge.out" 2>/dev/null)"
failed=0
for file in gradebook.csv results.json; do
  if cmp -s "$work/final/$file" "$work/whole/$file"; then
    echo "slurm-demo: merged $file is byte-identical to the unsharded run's ($(wc -c <"$work/final/$file") bytes)"
  else
    echo "slurm-demo: FAIL: merged $file differs from the unsharded run's"
    diff <(head -c 2000 "$work/final/$file") <(head -c 2000 "$work/whole/$file") | head -20 || true
    failed=1
  fi
done
[ "$failed" -eq 0 ] && echo "slurm-demo: ok" || { cat "$work/logs/slurmctld.log" | tail -20; exit 1; }
