#!/bin/bash
# Runs a furrow suite as N shards through GNU parallel (one workstation, or several over ssh), then
# merges them and writes the report: the same shards, folders and merge as the Slurm scripts.
#
#   experiments/slurm/furrow-parallel.sh [-P JOBS] [-t THREADS] [-S SSHLOGINS] SUITE RESULTS N
#
#   -P JOBS       shards running at once per machine (default: 1)
#   -t THREADS    worker threads per shard (furrow run --jobs; default: nproc / JOBS)
#   -S SSHLOGINS  GNU parallel's --sshlogin list, e.g. ':,node1,node2' (':' is this machine). Every
#                 machine needs furrow at the same path ($FURROW) and RESULTS on a shared filesystem;
#                 SUITE and RESULTS are made absolute.
#
# Each shard runs `furrow run SUITE --shard I/N --out RESULTS/shard-I --resume`, its output in
# RESULTS/shard-I.log, and GNU parallel's job log in RESULTS/parallel.joblog. Run the same
# command again after a failure or a kill: finished shards do nothing, the others go on from their
# journals. Environment: FURROW (the furrow binary; default build/bin/furrow of this checkout).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
die() { echo "furrow-parallel: $*" >&2; exit 2; }

per_host=1 threads="" sshlogin=""
while getopts "P:t:S:h" opt; do
  case $opt in
    P) per_host=$OPTARG ;;
    t) threads=$OPTARG ;;
    S) sshlogin=$OPTARG ;;
    *) sed -n '2,20p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 3 ] || die "usage: furrow-parallel.sh [-P JOBS] [-t THREADS] [-S SSHLOGINS] SUITE RESULTS N"
suite=$1 results=$2 shards=$3
[[ $shards =~ ^[0-9]+$ && $shards -ge 1 ]] || die "N: expected a number of shards, got '$shards'"
[[ $per_host =~ ^[0-9]+$ && $per_host -ge 1 ]] || die "-P: expected a number, got '$per_host'"
command -v parallel >/dev/null 2>&1 || die "GNU parallel is not installed (Debian: apt-get install parallel)"
[ -n "$threads" ] || threads=$(( $(nproc) / per_host > 0 ? $(nproc) / per_host : 1 ))

furrow=${FURROW:-}
if [ -z "$furrow" ]; then
  if [ -x "$here/../../build/bin/furrow" ]; then furrow=$(cd "$here/../../build/bin" && pwd)/furrow
  elif command -v furrow >/dev/null 2>&1; then furrow=$(command -v furrow)
  else die "no furrow binary: set FURROW=/path/to/build/bin/furrow (build it first with ./furrow build)"
  fi
fi
export FURROW=$furrow

mkdir -p "$results"
remote=()
if [ -n "$sshlogin" ]; then
  results=$(cd "$results" && pwd)
  [ -f "$suite" ] && suite=$(cd "$(dirname "$suite")" && pwd)/$(basename "$suite")
  remote=(--sshlogin "$sshlogin" --workdir "$PWD")
fi

# {} is the shard number; every other word is quoted here, once, for the shell parallel starts
q() { printf '%q' "$1"; }
cmd="$(q "$furrow") run $(q "$suite") --out $(q "$results/shard-"){} --shard {}/$shards"
cmd+=" --jobs $threads --resume > $(q "$results/shard-"){}.log 2>&1"
echo "furrow-parallel: $shards shard(s) of $suite, $per_host at a time${sshlogin:+ on $sshlogin}, $threads thread(s) each"
if ! seq 1 "$shards" | parallel --will-cite --halt soon,fail=1 -j "$per_host" "${remote[@]}" \
       --joblog "$results/parallel.joblog" "$cmd"; then
  echo "furrow-parallel: a shard failed; its log:" >&2
  for i in $(seq 1 "$shards"); do
    if [ -f "$results/shard-$i.log" ] && ! grep -q "^ran " "$results/shard-$i.log"; then
      echo "--- $results/shard-$i.log" >&2
      tail -n 20 "$results/shard-$i.log" >&2
    fi
  done
  die "rerun the same command to go on from the journals"
fi
bash "$here/furrow-merge.sbatch" "$results" "$shards"
