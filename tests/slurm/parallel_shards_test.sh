#!/bin/bash
# GNU parallel: experiments/slurm/furrow-parallel.sh runs a small suite as 3 shards on this machine,
# merges them, and the merged episodes.csv must be byte-identical to a plain `furrow run`. Running
# the same command again must do nothing and change nothing (every shard resumes from a whole
# journal).
#
#   parallel_shards_test.sh FURROW_BIN SOURCE_DIR
set -uo pipefail
furrow=${1:?usage: parallel_shards_test.sh FURROW_BIN SOURCE_DIR}
src=${2:?usage: parallel_shards_test.sh FURROW_BIN SOURCE_DIR}
fail() { echo "PARALLEL TEST FAILED: $*" >&2; exit 1; }
command -v parallel >/dev/null 2>&1 || fail "GNU parallel not found: install Debian's parallel (./furrow installs it)"
[ -x "$furrow" ] || fail "$furrow: not an executable furrow binary"
tmp=$(mktemp -d /tmp/furrow-parallel.XXXXXX) || fail "mktemp failed"
trap 'rm -rf "$tmp"' EXIT

cat > "$tmp/tiny.yaml" <<'YAML'
suite: tiny-parallel
sessions: [2]
tasks: [seeding]
targets: [0, 12, 24]
demo_seeds: [1]
workspace_guard: [false]
methods:
  - {method: conventional-1}
  - {method: proposed-2}
  - {method: pastor2009-1}
YAML
export FURROW=$furrow

timeout 300 "$furrow" run "$tmp/tiny.yaml" --jobs 2 --out "$tmp/plain" > "$tmp/plain.log" 2>&1 ||
  { cat "$tmp/plain.log"; fail "the plain run failed"; }
timeout 300 "$src/experiments/slurm/furrow-parallel.sh" -P 3 -t 1 "$tmp/tiny.yaml" "$tmp/results" 3 ||
  fail "furrow-parallel.sh failed"
for i in 1 2 3; do
  [ -s "$tmp/results/shard-$i/journal.csv" ] || fail "shard $i wrote no journal"
  [ -f "$tmp/results/shard-$i/episodes.csv" ] && fail "shard $i alone wrote episodes.csv"
done
[ "$(wc -l < "$tmp/results/parallel.joblog")" -eq 4 ] || fail "GNU parallel's job log does not list 3 jobs"
cmp "$tmp/plain/episodes.csv" "$tmp/results/merged/episodes.csv" || fail "merged episodes.csv differs from the plain run's"
[ -s "$tmp/results/merged/report.md" ] || fail "no report.md"
cp "$tmp/results/merged/episodes.csv" "$tmp/first.csv"
timeout 300 "$src/experiments/slurm/furrow-parallel.sh" -P 3 -t 1 "$tmp/tiny.yaml" "$tmp/results" 3 > "$tmp/again.log" 2>&1 ||
  { cat "$tmp/again.log"; fail "running it again failed"; }
for i in 1 2 3; do
  grep -q "^ran 0 episode(s)" "$tmp/results/shard-$i.log" || fail "shard $i ran again: $(cat "$tmp/results/shard-$i.log")"
done
cmp "$tmp/first.csv" "$tmp/results/merged/episodes.csv" || fail "running it again changed episodes.csv"
echo "PASS: 3 shards through GNU parallel, merged episodes.csv byte-identical to the plain run"
