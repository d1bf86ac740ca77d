#!/usr/bin/env bash
# make slurm-check: a one-node Slurm on this machine, a real sweep through Hydra's
# submitit launcher (conf/hydra/launcher/slurm.yaml), its four run folders checked, and
# the daemons it started stopped. Needs root (it installs slurm-wlm and munge with apt
# when they are missing). Not part of make test.
set -euo pipefail
PY=${PY:-.venv/bin/python}
WORK=$(mktemp -d /tmp/slurm-check.XXXXXX)
HOST=$(hostname -s)
CPUS=$(nproc)
MEM_MB=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 1024 ))
PIDS=()

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  echo "slurm-check: installing slurm-wlm and munge (apt)"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi

stop() {
  for pid in "${PIDS[@]}"; do kill "$pid" 2>/dev/null || true; done
  sleep 1
  for pid in "${PIDS[@]}"; do kill -9 "$pid" 2>/dev/null || true; done
}
trap stop EXIT

mkdir -p "$WORK"/{munge,state,spool,log}
# munge: a fresh key and a socket of our own, so nothing already running is touched
dd if=/dev/urandom of="$WORK/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$WORK/munge/munge.key"
SOCKET="$WORK/munge/munge.socket"
munged --force --key-file="$WORK/munge/munge.key" --socket="$SOCKET" \
  --pid-file="$WORK/munge/munged.pid" --log-file="$WORK/log/munged.log" \
  --seed-file="$WORK/munge/munge.seed"
sleep 1
PIDS+=("$(cat "$WORK/munge/munged.pid")")

cat > "$WORK/slurm.conf" <<CONF
ClusterName=local
SlurmctldHost=$HOST
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$SOCKET
CredType=cred/munge
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/log/slurmctld.log
SlurmdLogFile=$WORK/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
NodeName=$HOST CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=debug Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$WORK/slurm.conf"

slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 30); do
  [[ -s "$WORK/slurmctld.pid" && -s "$WORK/slurmd.pid" ]] && break
  sleep 1
done
PIDS+=("$(cat "$WORK/slurmd.pid")" "$(cat "$WORK/slurmctld.pid")")
for _ in $(seq 30); do
  sinfo -h -o "%T" 2>/dev/null | grep -qE "^idle" && break
  sleep 1
done
echo "slurm-check: $(sinfo -h -o '%P %D node(s) %T %c CPUs' 2>&1)"

SWEEP="$WORK/sweep"
echo "slurm-check: python train.py -m domain=gridworld method=friction_sampling,target seed=0,1 budget=smoke hydra/launcher=slurm ..."
"$PY" train.py -m domain=gridworld method=friction_sampling,target seed=0,1 budget=smoke \
  progress_bar=false hydra/launcher=slurm hydra.launcher.partition=debug \
  hydra.launcher.cpus_per_task=1 hydra.launcher.mem_gb=1 hydra.launcher.timeout_min=15 \
  hydra.sweep.dir="$SWEEP" 2>&1 | tee "$WORK/log/sweep.log" \
  | grep -v -e "^AdroitHand" -e "sacct" -e "accounting storage is disabled" | tail -n 8
# this one-node Slurm keeps no accounting (no slurmdbd), so submitit's sacct polls fail
# and it falls back to its result files; a cluster with accounting does not print this
echo "slurm-check: $(grep -c 'Bypassing sacct error' "$WORK/log/sweep.log" || true) sacct polls bypassed (no accounting here)"

status=0
for method in friction_sampling target; do
  for seed in 0 1; do
    run="$SWEEP/gridworld/$method/seed=$seed"
    got=$("$PY" -c "import json,sys; m=json.load(open(sys.argv[1])); print(m['status'], m['final_metric'], m['host'])" "$run/meta.json" 2>/dev/null || echo "missing")
    echo "slurm-check: gridworld/$method/seed=$seed: $got"
    [[ "$got" == finished* ]] || status=1
  done
done
for _ in $(seq 20); do [[ $(squeue -h | wc -l) == 0 ]] && break; sleep 1; done
echo "slurm-check: submitit job folders: $(ls "$SWEEP"/.submitit | tr '\n' ' ')"
echo "slurm-check: left in the queue: $(squeue -h -o '%i %T' | tr '\n' ' ')"
if [[ $status == 0 ]]; then
  echo "slurm-check: passed (4 run folders finished through Slurm)"
else
  echo "slurm-check: FAILED; logs in $WORK/log and $SWEEP/.submitit"
fi
exit $status
