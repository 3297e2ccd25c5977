#!/bin/bash
# Submits a furrow suite to Slurm: an N-task array (one shard each), then the merge and report as a
# job that starts when every task has succeeded.
#
#   experiments/slurm/submit.sh SUITE RESULTS N [SBATCH OPTIONS...]
#
# SBATCH OPTIONS (--partition, --account, --cpus-per-task, --time, ...) go to both jobs. Prints the
# two job ids. If a shard fails, the merge job is cancelled (--kill-on-invalid-dep) instead of
# waiting forever: resubmit that shard (FURROW_SHARDS=N sbatch --array=I ...), then the merge.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
[ $# -ge 3 ] || { echo "usage: submit.sh SUITE RESULTS N [SBATCH OPTIONS...]" >&2; exit 2; }
suite=$1 results=$2 shards=$3
shift 3
[[ $shards =~ ^[0-9]+$ && $shards -ge 1 ]] || { echo "submit.sh: N: expected a number, got '$shards'" >&2; exit 2; }

array=$(sbatch --parsable --array="1-$shards" "$@" "$here/furrow-array.sbatch" "$suite" "$results")
array=${array%%;*}   # --parsable prints "id" or "id;cluster"
merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes "$@" \
        "$here/furrow-merge.sbatch" "$results" "$shards")
merge=${merge%%;*}
echo "array job $array ($shards shard(s) of $suite into $results/shard-*)"
echo "merge job $merge (afterok:$array; writes $results/merged)"
