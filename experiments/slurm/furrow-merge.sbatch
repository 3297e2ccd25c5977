#!/bin/bash
# Merges the N shard folders of a suite and writes its report, once every shard has finished.
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID --kill-on-invalid-dep=yes \
#          experiments/slurm/furrow-merge.sbatch RESULTS N
#
# Reads RESULTS/shard-1 .. RESULTS/shard-N, writes RESULTS/merged (journal.csv, episodes.csv,
# summary.json, report.md, plots). It is plain bash too: GNU parallel's script and you can run it
# outside Slurm (bash experiments/slurm/furrow-merge.sbatch RESULTS N).
#
# Environment: FURROW (as in furrow-array.sbatch).
#SBATCH --job-name=furrow-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=furrow-merge-%j.log
set -euo pipefail

die() { echo "furrow-merge: $*" >&2; exit 2; }

[ $# -eq 2 ] || die "usage: furrow-merge.sbatch RESULTS N"
results=$1
shards=$2
[[ $shards =~ ^[0-9]+$ && $shards -ge 1 ]] || die "N: expected a number of shards, got '$shards'"

furrow=${FURROW:-}
if [ -z "$furrow" ]; then
  if command -v furrow >/dev/null 2>&1; then furrow=$(command -v furrow)
  elif [ -x "${SLURM_SUBMIT_DIR:-.}/build/bin/furrow" ]; then furrow=${SLURM_SUBMIT_DIR:-.}/build/bin/furrow
  else die "no furrow binary: set FURROW=/path/to/build/bin/furrow"
  fi
fi

dirs=()
for i in $(seq 1 "$shards"); do
  [ -f "$results/shard-$i/journal.csv" ] || die "$results/shard-$i/journal.csv: missing (did shard $i run?)"
  dirs+=("$results/shard-$i")
done
"$furrow" merge "${dirs[@]}" --out "$results/merged"
"$furrow" report "$results/merged"
echo "furrow-merge: $shards shard(s) merged into $results/merged"
