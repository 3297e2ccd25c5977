#!/bin/bash
# A real single-node Slurm (Debian's slurm-wlm, AuthType=auth/none, no munge, no systemd) runs a
# suite as a 3-task job array through experiments/slurm/submit.sh; the dependent job merges the
# shards (and writes the report); the merged episodes.csv must be byte-identical to a plain
# `furrow run` of the same suite.
#
#   slurm_array_test.sh FURROW_BIN SOURCE_DIR
#
# slurmctld and slurmd run in the foreground (-D) as background children of this script, with
# their config, state, spool, logs and pid files in a temporary folder, on random free ports. They
# are stopped through their pid files on every exit path (trap). Every wait has a timeout, and a
# node that goes DRAIN/DOWN (as it does with proctrack/cgroup in a container) fails the test at
# once with Slurm's reason. Exit 0: passed; 1: failed (with the reason); 77: skipped (not root).
#
# Environment: FURROW_SLURM_SUITE (default: quick), FURROW_SLURM_TIMEOUT (seconds for the jobs,
# default 300), FURROW_SLURM_PROCTRACK (default proctrack/linuxproc; proctrack/cgroup shows the
# drain detection), FURROW_KEEP_TMP=1 keeps the temporary folder.
set -uo pipefail

furrow=${1:?usage: slurm_array_test.sh FURROW_BIN SOURCE_DIR}
src=${2:?usage: slurm_array_test.sh FURROW_BIN SOURCE_DIR}
suite=${FURROW_SLURM_SUITE:-quick}
job_timeout=${FURROW_SLURM_TIMEOUT:-300}
shards=3
now_ms() { echo $(( $(date +%s%N) / 1000000 )); }
secs() { printf '%d.%d' $(( $1 / 1000 )) $(( ($1 % 1000) / 100 )); }  # ms -> s.d
t0=$(now_ms)

say() { printf '[slurm-test %6ss] %s\n' "$(secs $(( $(now_ms) - t0 )))" "$*"; }
fail() {
  echo "SLURM TEST FAILED: $*" >&2
  exit 1
}

# ---- preconditions: never a silent pass ----
for tool in slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
  command -v "$tool" >/dev/null 2>&1 ||
    fail "'$tool' not found: install Debian's slurm-wlm (./furrow installs it)"
done
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIPPED: slurmd must run as root to start jobs; run this test as root (CI does)"
  exit 77
fi
[ -x "$furrow" ] || fail "$furrow: not an executable furrow binary"

tmp=$(mktemp -d /tmp/furrow-slurm.XXXXXX) || fail "mktemp failed"
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/log" "$tmp/work"
export SLURM_CONF=$tmp/slurm.conf
ref_pid=""
passed=0

stop_pidfile() {  # stop_pidfile FILE NAME: TERM, wait up to 10 s, then KILL
  local f=$1 pid i
  [ -s "$f" ] || return 0
  pid=$(cat "$f")
  kill -0 "$pid" 2>/dev/null || return 0
  kill -TERM "$pid" 2>/dev/null
  for i in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.2; done
  echo "slurm-test: $2 (pid $pid) ignored SIGTERM for 10 s: SIGKILL" >&2
  kill -KILL "$pid" 2>/dev/null
}
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  if [ -s "$tmp/slurmctld.pid" ] && kill -0 "$(cat "$tmp/slurmctld.pid")" 2>/dev/null; then
    # cancel what is left and give slurmstepd 10 s to end its tasks before slurmd goes
    if [ -n "$(squeue -h -o %i 2>/dev/null)" ]; then
      scancel --quiet --user root 2>/dev/null
      for i in $(seq 1 50); do [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break; sleep 0.2; done
    fi
  fi
  [ -n "$ref_pid" ] && kill "$ref_pid" 2>/dev/null
  stop_pidfile "$tmp/slurmd.pid" slurmd
  stop_pidfile "$tmp/slurmctld.pid" slurmctld
  # the -D daemons are our children: reap them, whatever their pid files said
  for f in "$tmp/slurmd.bgpid" "$tmp/slurmctld.bgpid"; do
    [ -s "$f" ] && { kill -KILL "$(cat "$f")" 2>/dev/null; wait "$(cat "$f")" 2>/dev/null; }
  done
  if [ "$passed" != 1 ]; then
    for log in "$tmp"/log/slurmctld.log "$tmp"/log/slurmd.log "$tmp"/work/*.log "$tmp"/ref.log; do
      [ -f "$log" ] || continue
      echo "----- last lines of $log" >&2
      tail -n 25 "$log" >&2
    done
  fi
  if [ "${FURROW_KEEP_TMP:-0}" = 1 ]; then echo "slurm-test: kept $tmp"; else rm -rf "$tmp"; fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

port_free() {  # nothing listens on 127.0.0.1:$1
  if command -v ss >/dev/null 2>&1; then
    ! ss -Htln "sport = :$1" 2>/dev/null | grep -q .
  else
    ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null
  fi
}

write_conf() {  # write_conf CTLD_PORT SLURMD_PORT
  # CPUs=3 (config_overrides: trust the config, not the hardware) lets the 3 array tasks start at
  # once on a 2-core machine instead of waiting a scheduler cycle for the third.
  cat > "$SLURM_CONF" <<EOF
ClusterName=furrowtest
SlurmctldHost=localhost
SlurmctldPort=$1
SlurmdPort=$2
SlurmUser=root
SlurmdUser=root
AuthType=auth/none
CredType=cred/none
MailProg=/bin/true
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=${FURROW_SLURM_PROCTRACK:-proctrack/linuxproc}
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=localhost NodeAddr=127.0.0.1 CPUs=3 RealMemory=500 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
}

node_state() { sinfo -h -n localhost -o %T 2>/dev/null | head -n 1; }
node_reason() {
  scontrol show node localhost 2>/dev/null | grep -o 'Reason=.*' || echo "Reason=(none given)"
}
check_node() {  # fail fast on a drained/down node or a dead daemon
  local s
  kill -0 "$(cat "$tmp/slurmctld.bgpid")" 2>/dev/null || fail "slurmctld died (log below)"
  kill -0 "$(cat "$tmp/slurmd.bgpid")" 2>/dev/null || fail "slurmd died (log below)"
  s=$(node_state)
  case $s in
    *drain*|*drng*|*down*|*fail*|*maint*|*not_responding*|*inval*)
      fail "node localhost is '$s': $(node_reason)" ;;
  esac
}

# ---- the reference: a plain run, started now so it overlaps Slurm's start-up ----
say "plain run of suite $suite (reference) in the background"
"$furrow" run "$suite" --out "$tmp/plain" --jobs 2 > "$tmp/ref.log" 2>&1 &
ref_pid=$!

# ---- start Slurm: random free ports, up to 3 tries ----
started=0
for attempt in 1 2 3; do
  ctld_port=$((20000 + RANDOM % 20000))
  slurmd_port=$((ctld_port + 1))
  port_free "$ctld_port" && port_free "$slurmd_port" || continue
  write_conf "$ctld_port" "$slurmd_port"
  rm -f "$tmp"/*.pid "$tmp"/*.bgpid
  slurmctld -D -i -f "$SLURM_CONF" > "$tmp/log/slurmctld.out" 2>&1 &
  echo $! > "$tmp/slurmctld.bgpid"
  # wait (10 s at most) until the controller answers
  for i in $(seq 1 50); do
    scontrol ping 2>/dev/null | grep -q UP && break
    kill -0 "$(cat "$tmp/slurmctld.bgpid")" 2>/dev/null || break
    sleep 0.2
  done
  if ! scontrol ping 2>/dev/null | grep -q UP; then
    say "slurmctld did not come up on port $ctld_port (try $attempt): $(tail -n 3 "$tmp/log/slurmctld.out" | tr '\n' ' ')"
    kill -KILL "$(cat "$tmp/slurmctld.bgpid")" 2>/dev/null; wait "$(cat "$tmp/slurmctld.bgpid")" 2>/dev/null
    continue
  fi
  slurmd -D -N localhost -f "$SLURM_CONF" > "$tmp/log/slurmd.out" 2>&1 &
  echo $! > "$tmp/slurmd.bgpid"
  started=1
  break
done
[ "$started" = 1 ] || fail "slurmctld would not start in 3 tries: $(tail -n 5 "$tmp/log/slurmctld.out" 2>/dev/null | tr '\n' ' ')"

# the node must register as idle within 20 s
state=""
for i in $(seq 1 100); do
  check_node
  state=$(node_state)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || fail "node localhost did not become idle in 20 s (state '$state', $(node_reason)); slurmd said: $(tail -n 5 "$tmp/log/slurmd.out" | tr '\n' ' ')"
say "slurm $(sinfo -V | awk '{print $2}') up: slurmctld pid $(cat "$tmp/slurmctld.bgpid"), slurmd pid $(cat "$tmp/slurmd.bgpid"), node idle"

# ---- submit exactly as experiments/slurm/README.md says ----
cd "$tmp/work" || fail "cd $tmp/work"
t_submit=$(now_ms)
submitted=$(FURROW="$furrow" "$src/experiments/slurm/submit.sh" "$suite" "$tmp/results" "$shards" --cpus-per-task=1 2>&1) ||
  fail "submit.sh failed: $submitted"
echo "$submitted"
array_id=$(echo "$submitted" | sed -n 's/^array job \([0-9]*\).*/\1/p')
merge_id=$(echo "$submitted" | sed -n 's/^merge job \([0-9]*\).*/\1/p')
[ -n "$array_id" ] && [ -n "$merge_id" ] || fail "could not read the job ids from submit.sh: $submitted"

job_state() { scontrol show job "$1" -o 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -n 1 | cut -d= -f2; }
task_states() { scontrol show job "$array_id" -o 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 | sort | uniq -c | tr -s ' \n' ' '; }

# ---- wait for the merge job, failing fast on anything that cannot end well ----
deadline=$(( $(date +%s) + job_timeout ))
array_done=""
while :; do
  check_node
  states=$(scontrol show job "$array_id" -o 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2)
  if echo "$states" | grep -qE 'FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE|PREEMPTED'; then
    fail "an array task did not succeed: $(task_states)"
  fi
  if [ -z "$array_done" ] && [ -n "$states" ] && ! echo "$states" | grep -qvE '^COMPLETED$'; then
    array_done=$(now_ms)
    say "array job $array_id: all $shards tasks COMPLETED"
  fi
  m=$(job_state "$merge_id")
  case $m in
    COMPLETED) break ;;
    FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE)
      fail "merge job $merge_id ended $m: $(scontrol show job "$merge_id" -o | grep -o 'Reason=[^ ]*')" ;;
    PENDING)
      reason=$(scontrol show job "$merge_id" -o | grep -o 'Reason=[^ ]*')
      case $reason in
        *DependencyNeverSatisfied*|*PartitionDown*|*PartitionInactive*|*ReqNodeNotAvail*)
          fail "merge job $merge_id can never start: $reason (array: $(task_states))" ;;
      esac ;;
    "") fail "merge job $merge_id vanished from slurmctld" ;;
  esac
  [ "$(date +%s)" -lt "$deadline" ] || fail "timed out after ${job_timeout}s: array $(task_states), merge $m"
  sleep 0.5
done
t_merged=$(now_ms)
say "merge job $merge_id COMPLETED"

# ---- the reference run must be done too (bounded wait) ----
for i in $(seq 1 $((job_timeout * 5))); do kill -0 "$ref_pid" 2>/dev/null || break; sleep 0.2; done
kill -0 "$ref_pid" 2>/dev/null && fail "the plain run did not finish in ${job_timeout}s"
wait "$ref_pid"; ref_rc=$?; ref_pid=""
[ "$ref_rc" = 0 ] || fail "the plain furrow run exited $ref_rc"

# ---- what must hold ----
merged=$tmp/results/merged/episodes.csv
plain=$tmp/plain/episodes.csv
[ -s "$plain" ] || fail "$plain: missing or empty"
[ -s "$merged" ] || fail "$merged: missing or empty"
rows=$(( $(wc -l < "$plain") - 1 ))
[ "$rows" -gt 0 ] || fail "the plain run wrote no rows"
total=0
for i in $(seq 1 "$shards"); do
  d=$tmp/results/shard-$i
  [ -f "$d/episodes.csv" ] && fail "$d/episodes.csv: a single shard wrote the suite's final file"
  n=$(grep -vc '^#' "$d/journal.csv")   # the episodes: every line but the header
  [ "$n" -gt 0 ] || fail "$d/journal.csv: shard $i ran nothing"
  total=$((total + n))
  ls "$tmp/work"/furrow-shard-"${array_id}"_"$i".log > /dev/null 2>&1 || fail "no Slurm log for task $i in $tmp/work"
done
[ "$total" -eq "$rows" ] || fail "the shard journals hold $total episodes, the suite $rows"
# and each episode once (which shard holds which: furrow's shard_order, not this script's)
twice=$(cat "$tmp"/results/shard-*/journal.csv | grep -v '^#' | cut -d, -f1 | sort -n | uniq -d | head -n 1)
[ -z "$twice" ] || fail "episode $twice is in two shards' journals"
[ -s "$tmp/results/merged/summary.json" ] || fail "the merge job wrote no summary.json"
if ! cmp "$plain" "$merged"; then
  diff "$plain" "$merged" | head -n 20 >&2
  fail "merged episodes.csv differs from the plain run's"
fi
[ -s "$tmp/results/merged/report.md" ] || fail "furrow report wrote no report.md"

t1=$(now_ms)
say "PASS: $rows rows, merged episodes.csv byte-identical to the plain run"
echo "wall time: $(secs $((t1 - t0))) s in all (start-up $(secs $((t_submit - t0))) s," \
  "submit to array done $(secs $((${array_done:-$t_merged} - t_submit))) s, to merge done $(secs $((t_merged - t_submit))) s)"
passed=1
exit 0
