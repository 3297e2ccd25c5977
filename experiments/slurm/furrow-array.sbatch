#!/bin/bash
# One shard of a furrow suite per Slurm array task.
#
#   sbatch --array=1-N experiments/slurm/furrow-array.sbatch SUITE RESULTS
#
# Task I of N runs `furrow run SUITE --shard I/N --resume` into RESULTS/shard-I. --resume is always
# on, so a requeued or resubmitted task goes on from its journal instead of starting over (and a
# task whose shard is already whole does nothing). Then run experiments/slurm/furrow-merge.sbatch
# as a dependent job (experiments/slurm/submit.sh does both).
#
# Environment:
#   FURROW         the furrow binary (default: `furrow` on PATH, else $SLURM_SUBMIT_DIR/build/bin/furrow)
#   FURROW_JOBS    worker threads per task (default: $SLURM_CPUS_PER_TASK, else 1)
#   FURROW_SHARDS  N, when the array holds only some of the shards (rerunning shards 4 and 7 of 10:
#                  FURROW_SHARDS=10 sbatch --array=4,7 ...); without it the array must be 1-N
#SBATCH --job-name=furrow-shard
#SBATCH --cpus-per-task=2
#SBATCH --time=12:00:00
#SBATCH --requeue
#SBATCH --output=furrow-shard-%A_%a.log
set -euo pipefail

die() { echo "furrow-array: $*" >&2; exit 2; }

[ $# -eq 2 ] || die "usage: sbatch --array=1-N furrow-array.sbatch SUITE RESULTS"
suite=$1
results=$2
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || die "not a Slurm array task: submit with sbatch --array=1-N"
id=$SLURM_ARRAY_TASK_ID
if [ -n "${FURROW_SHARDS:-}" ]; then
  shards=$FURROW_SHARDS
else
  shards=$SLURM_ARRAY_TASK_COUNT
  # --shard I/N needs task ids 1..N: --array=0-9 or 1-10:2 would silently lose shards
  if [ "${SLURM_ARRAY_TASK_MIN:-}" != 1 ] || [ "${SLURM_ARRAY_TASK_MAX:-}" != "$shards" ]; then
    die "the array must be 1-N (got ids ${SLURM_ARRAY_TASK_MIN:-?}..${SLURM_ARRAY_TASK_MAX:-?}, $shards task(s)); to rerun some shards set FURROW_SHARDS=N"
  fi
fi
[[ $id =~ ^[0-9]+$ && $shards =~ ^[0-9]+$ && $id -ge 1 && $id -le $shards ]] || die "task id $id is not a shard of 1..$shards"

furrow=${FURROW:-}
if [ -z "$furrow" ]; then
  if command -v furrow >/dev/null 2>&1; then furrow=$(command -v furrow)
  elif [ -x "${SLURM_SUBMIT_DIR:-.}/build/bin/furrow" ]; then furrow=${SLURM_SUBMIT_DIR:-.}/build/bin/furrow
  else die "no furrow binary: set FURROW=/path/to/build/bin/furrow (build it first with ./furrow build)"
  fi
fi
jobs=${FURROW_JOBS:-${SLURM_CPUS_PER_TASK:-1}}

mkdir -p "$results"
echo "furrow-array: shard $id/$shards of $suite on $(hostname) into $results/shard-$id ($jobs thread(s))"
exec "$furrow" run "$suite" --out "$results/shard-$id" --shard "$id/$shards" --jobs "$jobs" --resume
