#!/usr/bin/env bash
# A robosmc campaign as a Slurm job array: one shard per array task, each into its own database.
#
#   sbatch --array=0-(N-1) scripts/slurm/campaign.sbatch CAMPAIGN.yaml OUTDIR [robosmc flags...]
#
# Array task i of N runs
#
#   robosmc campaign CAMPAIGN.yaml --out OUTDIR/shard_i --shard i/N [--resume] --quiet ...
#
# i.e. the campaign's runs j with j mod N == i. --resume is added when the shard's database
# exists already, so a requeued task (node failure, preemption: the script asks for --requeue) or
# a resubmitted array continues where it stopped and never redoes a recorded run. When every task
# has finished, join the shards (the statistics are computed on the whole campaign):
#
#   robosmc campaign merge OUTDIR/merged OUTDIR/shard_*
#
# e.g. as a job that waits for the array:
#   jobid=$(sbatch --parsable --array=0-7 scripts/slurm/campaign.sbatch c.yaml out)
#   sbatch --dependency=afterok:$jobid --wrap "robosmc campaign merge out/merged out/shard_*"
#
# The records of the merged campaign are those of the same campaign run at once (its
# summary.json's records_sha256 is the same), as long as every node computes alike (same
# binary, same CPU family). Relative paths are the submit folder's (sbatch starts the job there).
# Environment: ROBOSMC = the robosmc executable (default: robosmc on PATH, else
# build/app/robosmc under the submit folder); ROBOSMC_JOBS = threads per task (default
# SLURM_CPUS_PER_TASK, else 1).
#SBATCH --job-name=robosmc-campaign
#SBATCH --output=robosmc-campaign_%A_%a.out
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --requeue
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=0-(N-1) $0 CAMPAIGN.yaml OUTDIR [robosmc campaign flags...]" >&2
  exit 2
fi
campaign=$1
outdir=$2
shift 2

if [ -z "${SLURM_ARRAY_TASK_ID:-}" ] || [ -z "${SLURM_ARRAY_TASK_COUNT:-}" ]; then
  echo "campaign.sbatch: not an array task; submit with sbatch --array=0-(N-1)" >&2
  exit 2
fi
task=$SLURM_ARRAY_TASK_ID
count=$SLURM_ARRAY_TASK_COUNT
# shards are 0..N-1: the array must be exactly that range (a step or a list would skip runs)
min=${SLURM_ARRAY_TASK_MIN:-0}
max=${SLURM_ARRAY_TASK_MAX:-$((count - 1))}
if [ "$min" -ne 0 ] || [ "$max" -ne $((count - 1)) ]; then
  echo "campaign.sbatch: the array must be 0-(N-1) (here $min-$max with $count tasks):" \
    "every shard i of N must run" >&2
  exit 2
fi

robosmc=${ROBOSMC:-}
if [ -z "$robosmc" ]; then
  robosmc=$(command -v robosmc || true)
  [ -n "$robosmc" ] || robosmc=${SLURM_SUBMIT_DIR:-.}/build/app/robosmc
fi
jobs=${ROBOSMC_JOBS:-${SLURM_CPUS_PER_TASK:-1}}

shard_dir=$outdir/shard_$task
resume=()
if [ -e "$shard_dir/campaign.sqlite" ]; then
  resume=(--resume)  # a requeued or resubmitted task: continue this shard
fi

echo "campaign.sbatch: task $task of $count on $(hostname), ${resume[*]:-new shard} -> $shard_dir"
exec "$robosmc" campaign "$campaign" --out "$shard_dir" --shard "$task/$count" --jobs "$jobs" \
  "${resume[@]}" --quiet "$@"
