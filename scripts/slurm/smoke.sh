#!/usr/bin/env bash
# Slurm smoke test of scripts/slurm/campaign.sbatch on this one machine (needs root; not in CI):
# installs slurm-wlm and munge when missing, writes a one-node cluster's slurm.conf into a work
# folder (nothing under /etc/slurm is touched: every Slurm command gets SLURM_CONF), starts munged
# (if none runs), slurmctld and slurmd, submits a 2-task array of a small campaign through
# campaign.sbatch, waits, submits it again (each task must resume its shard, records unchanged, as
# a requeued task would), merges the shards and compares the merged records' digest
# (summary.json's records_sha256) with a serial run of the same campaign; then, when mpirun is
# installed and robosmc built with ROBOSMC_MPI, `mpirun` inside a 2-task allocation against the
# same digest. Prints PASS or FAIL and the times, and stops the daemons it started.
#
#   scripts/slurm/smoke.sh [WORK_DIR]      (default /tmp/robosmc_slurm_smoke)
#
# ROBOSMC = the robosmc executable (default build/app/robosmc). Containers without systemd or a
# writable cgroup tree are fine: process tracking by /proc (proctrack/linuxproc), no task
# plugin (task/none), no accounting, daemons started by hand.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
work=${1:-/tmp/robosmc_slurm_smoke}
robosmc=${ROBOSMC:-$root/build/app/robosmc}
start_all=$(date +%s.%N)

if [ "$(id -u)" -ne 0 ]; then
  echo "smoke.sh: run as root (it installs packages and starts daemons)" >&2
  exit 2
fi
if [ ! -x "$robosmc" ]; then
  echo "smoke.sh: no robosmc at $robosmc (build it, or set ROBOSMC)" >&2
  exit 2
fi

# --- packages ----------------------------------------------------------------------------------
missing=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "smoke.sh: installing ${missing[*]}"
  apt-get update -q >/dev/null
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}" \
    >/dev/null
fi

# --- the cluster: one node, this machine ---------------------------------------------------------
rm -rf "$work"
mkdir -p "$work"/{state,spool,log}
export SLURM_CONF=$work/slurm.conf
node=$(hostname -s)
# the node as slurmd sees it (CPUs, sockets, cores, memory), so it is not drained for a mismatch
hardware=$(slurmd -C | head -1 | sed -e "s/^NodeName=[^ ]*//" -e "s/UpTime=.*//")
cat > "$SLURM_CONF" <<CONF
# robosmc smoke test: a one-node cluster on $node (scripts/slurm/smoke.sh)
ClusterName=robosmc-smoke
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=6917
SlurmdPort=6918
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
# no systemd and no writable cgroups in a container: /proc tracking, no task plugin
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$node NodeAddr=127.0.0.1 $hardware State=UNKNOWN
PartitionName=smoke Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF

started=()  # pid files of the daemons this script started, stopped on exit
stop_daemons() {
  for pidfile in "${started[@]}"; do
    [ -s "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
}
trap stop_daemons EXIT

# munge: a key, and munged unless one runs already
if [ ! -s /etc/munge/munge.key ]; then
  echo "smoke.sh: creating /etc/munge/munge.key"
  mkdir -p /etc/munge
  dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
  chown munge:munge /etc/munge/munge.key
  chmod 400 /etc/munge/munge.key
fi
if ! munge -n </dev/null >/dev/null 2>&1; then
  mkdir -p /run/munge /var/log/munge /var/lib/munge
  chown munge:munge /run/munge /var/log/munge /var/lib/munge
  runuser -u munge -- /usr/sbin/munged
  started+=(/run/munge/munged.pid)
  for _ in $(seq 50); do munge -n </dev/null >/dev/null 2>&1 && break; sleep 0.1; done
fi
munge -n </dev/null | unmunge >/dev/null || { echo "FAIL: munge does not work"; exit 1; }

slurmctld -c
started+=("$work/slurmctld.pid")
slurmd
started+=("$work/slurmd.pid")
for _ in $(seq 120); do
  state=$(sinfo -h -n "$node" -o %t 2>/dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 0.5
done
if [ "$state" != "idle" ]; then
  echo "FAIL: the node is '$state', not idle"
  tail -5 "$work/log/slurmctld.log" "$work/log/slurmd.log"
  exit 1
fi

# --- a small campaign: 2 controllers, 2 grid values x 8 draws = 16 runs ---------------------------
cat > "$work/tiny.yaml" <<'YAML'
name: tiny
plant: {type: planar_arm, lengths: [1.0, 0.8], masses: [2.0, 1.8], torque_limit: [60.0, 30.0]}
trajectory: {type: quintic, q1: [0.5, 0.5], duration: 0.1}
sample_time: 0.001
duration: 0.2
sensors: {position_noise_std: 1.0e-4}
controllers:
  - {name: pd, type: pd, kp: 400.0, kd: 40.0, gravity_compensation: true,
     model: {type: planar_arm, lengths: [1.0, 0.8], masses: [2.0, 1.5]}}
  - {name: ct, type: computed_torque, kp: 400.0, kd: 40.0,
     model: {type: planar_arm, lengths: [1.0, 0.8], masses: [2.0, 1.5]}}
YAML
cat > "$work/c.yaml" <<'YAML'
name: slurm_smoke
scenario: tiny.yaml
seed: 3
draws: 8
error_bound: 0.01
vary:
  - {key: plant.masses, scale: {uniform: [0.8, 1.2]}, per_element: true}
  - {key: sensors.position_noise_std, set: [1.0e-5, 1.0e-3]}
YAML

# --- the array, through campaign.sbatch ------------------------------------------------------------
wait_job() {
  for _ in $(seq 600); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 0.5
  done
}
# submits the 2-task array, waits for it; prints and sets `states` (count, state, exit code)
run_array() {
  local tag=$1 jobid
  jobid=$(sbatch --parsable --array=0-1 --chdir="$work" --output="$work/${tag}_%a.out" \
    --export=ALL,ROBOSMC="$robosmc" "$root/scripts/slurm/campaign.sbatch" c.yaml out)
  echo "smoke.sh: submitted array job $jobid ($tag)"
  wait_job "$jobid"
  states=$(scontrol -o show job "$jobid" | grep -o 'JobState=[A-Z_]* .*ExitCode=[0-9:]*' |
    sed -E 's/JobState=([A-Z_]*) .*ExitCode=([0-9:]*)/\1 \2/' | sort | uniq -c | tr -s ' ' | tr '\n' ';')
  echo "smoke.sh: array tasks: $states"
  for t in 0 1; do sed "s/^/  task $t: /" "$work/${tag}_$t.out"; done
}
start_job=$(date +%s.%N)
run_array first
first_states=$states
end_job=$(date +%s.%N)
# the same array again, as a requeue would: each task finds its shard's database and resumes it
# (nothing left to do), the records unchanged
shard0=$(sed -n 's/.*"records_sha256": "\([0-9a-f]*\)".*/\1/p' "$work/out/shard_0/summary.json")
run_array again
resumed=$(grep -c -- '--resume -> ' "$work"/again_*.out | awk -F: '{ n += $2 } END { print n }')
shard0_again=$(sed -n 's/.*"records_sha256": "\([0-9a-f]*\)".*/\1/p' "$work/out/shard_0/summary.json")

# --- merge, and the serial campaign ----------------------------------------------------------------
digest() { sed -n 's/.*"records_sha256": "\([0-9a-f]*\)".*/\1/p' "$1/summary.json" 2>/dev/null; }
"$robosmc" campaign merge "$work/out/merged" "$work"/out/shard_* --quiet || true
(cd "$work" && "$robosmc" campaign c.yaml --out serial --quiet)
merged=$(digest "$work/out/merged")
serial=$(digest "$work/serial")

# --- mpirun inside a Slurm allocation (2 tasks), when robosmc is built with ROBOSMC_MPI -------------
mpi="skipped (no mpirun)"
if command -v mpirun >/dev/null; then
  jobid=$(sbatch --parsable -n 2 --chdir="$work" --output="$work/mpi.out" \
    --export=ALL,OMPI_ALLOW_RUN_AS_ROOT=1,OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
    --wrap "mpirun --quiet '$robosmc' campaign c.yaml --out mpi")
  echo "smoke.sh: submitted mpirun job $jobid"
  wait_job "$jobid"
  sed 's/^/  mpirun: /' "$work/mpi.out" | grep -E 'runs by rank|robosmc:' || true
  if grep -q "built without MPI" "$work/mpi.out"; then
    mpi="skipped (robosmc built without ROBOSMC_MPI)"
  elif [ -n "$serial" ] && [ "$(digest "$work/mpi")" = "$serial" ]; then
    mpi="mpirun -np 2 in an allocation = serial"
  else
    mpi="FAIL (mpirun in an allocation: digest '$(digest "$work/mpi")')"
  fi
fi
records=$(sed -n 's/.*"records": \([0-9]*\).*/\1/p' "$work/out/merged/summary.json" 2>/dev/null | head -1)
end_all=$(date +%s.%N)
timing=$(awk -v a="$start_job" -v b="$end_job" -v c="$start_all" -v d="$end_all" \
  'BEGIN { printf "array job %.1f s (submit to done), whole smoke %.1f s", b - a, d - c }')

if [ -n "$merged" ] && [ "$merged" = "$serial" ] && [ "$first_states" = " 2 COMPLETED 0:0;" ] &&
  [ "$states" = " 2 COMPLETED 0:0;" ] && [ "$resumed" = 2 ] && [ "$shard0" = "$shard0_again" ] &&
  [ "${mpi#FAIL}" = "$mpi" ]; then
  echo "PASS: 2-task Slurm array: merged = serial ($records records, digest ${merged:0:16}…)," \
    "resubmitted array resumed both shards unchanged; $mpi; $timing"
else
  echo "FAIL: merged digest '${merged}' vs serial '${serial}'; array tasks: $first_states then" \
    "$states; shards resumed: $resumed of 2; shard 0 '$shard0' -> '$shard0_again'; $mpi; $timing"
  exit 1
fi
