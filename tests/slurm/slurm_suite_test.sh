#!/usr/bin/env bash
# The smoke suite on a real single-node Slurm (Debian's slurmctld, slurmd and munged, started by
# tests/slurm/local_slurm.sh in a scratch folder): scripts/slurm/submit runs it as a 3-task job
# array plus the merge job; the merged trial rows (`kecra trials --records`) and Table 1 must equal
# a local `kecra run` of the same suite. Then a second submission, with per-shard LLM caches, has
# array task 2 cancelled (scancel) after its first trials: the merge job never runs, task 2
# resubmitted alone continues its database, and the merge after it gives the same rows again.
# Exit 77 (ctest: skipped) only where Slurm cannot start here, with local_slurm.sh's reason.
# Usage: slurm_suite_test.sh KECRA_BINARY
set -euo pipefail
kecra="$(realpath "${1:?usage: slurm_suite_test.sh KECRA_BINARY}")"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
submit="$repo/scripts/slurm/submit"
work="$(mktemp -d /tmp/kecra_slurm_test.XXXXXX)"
cluster="$work/cluster"
ok=0

finish() {
  "$here/local_slurm.sh" stop "$cluster" > /dev/null 2>&1 || true
  if [ "$ok" = 1 ]; then
    rm -rf "$work"
  else
    for log in "$work"/run*/logs/*.log; do [ -f "$log" ] && { echo "--- $log"; tail -20 "$log"; }; done
    echo "slurm test: FAILED; its files are kept in $work"
  fi
}
trap finish EXIT
fail() { echo "slurm test: $*" >&2; exit 1; }
step() { echo "slurm test: $(date -u +%T) $*"; }

set +e
exports="$("$here/local_slurm.sh" start "$cluster")"
rc=$?
set -e
if [ "$rc" = 77 ]; then ok=1; exit 77; fi  # the reason is on stderr already
[ "$rc" = 0 ] || fail "local_slurm.sh start failed (exit $rc)"
eval "$exports"
step "Slurm is up ($SLURM_CONF)"

# The state of a job (an array task as ID_K): PENDING, RUNNING, COMPLETED, CANCELLED, FAILED, ...
state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -1; }
# Waits (at most $2 seconds) until job $1 is in a final state; prints that state.
wait_done() {
  local deadline=$((SECONDS + $2)) s
  while [ $SECONDS -lt $deadline ]; do
    s="$(state "$1")"
    case "$s" in COMPLETED|CANCELLED|FAILED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|PREEMPTED|DEADLINE|BOOT_FAIL) echo "$s"; return ;; esac
    sleep 0.5
  done
  echo "TIMEOUT_WAITING($s)"
}
# The job ids submit printed: "job array ID, merge job ID".
array_of() { sed -n 's/.*job array \([0-9]*\).*/\1/p' <<< "$1" | head -1; }
merge_of() { sed -n 's/.*merge job \([0-9]*\).*/\1/p' <<< "$1" | head -1; }
records() { "$kecra" trials --records "$1"; }
trials_in() { if [ -f "$1" ]; then "$kecra" trials --records "$1" 2> /dev/null | wc -l; else echo 0; fi; }
table() { "$kecra" table "$1" --format csv | sed 's/,[^,]*$//'; }  # the last column names the file

cd "$work"
step "local run of the smoke suite"
"$kecra" run smoke --quiet --jobs 2 --out "$work/local.db" > /dev/null
expected="$(records "$work/local.db")"
[ "$(wc -l <<< "$expected")" = 18 ] || fail "the local run holds $(wc -l <<< "$expected") trials, not 18"

step "submit: 3 shards and the merge"
out="$("$submit" smoke --shards 3 --cpus 1 --run-dir "$work/run1" --kecra "$kecra")"
echo "$out"
array="$(array_of "$out")" merge="$(merge_of "$out")"
{ [ -n "$array" ] && [ -n "$merge" ]; } || fail "submit printed no job ids"
s="$(wait_done "$merge" 300)"
[ "$s" = COMPLETED ] || fail "the merge job $merge ended $s; array tasks: $(for k in 1 2 3; do printf '%s ' "$(state "${array}_$k")"; done)"
[ "$(records "$work/run1/merged.db")" = "$expected" ] || fail "the merged rows differ from the local run's"
[ "$(table "$work/run1/merged.db")" = "$(table "$work/local.db")" ] || fail "the merged Table 1 differs from the local run's"
{ [ -s "$work/run1/table1.md" ] && [ -s "$work/run1/report.html" ]; } || fail "the merge job wrote no table1.md or report.html"
step "merged rows equal the local run's (18 trials)"

step "submit again with per-shard caches; cancel task 2 after its first trial"
out="$("$submit" smoke --shards 3 --cpus 1 --run-dir "$work/run2" --kecra "$kecra" --cache-per-shard)"
array="$(array_of "$out")" merge="$(merge_of "$out")"
shard2="$work/run2/shards/shard-2-of-3.db"
shard2_trials="$(sed -n 's|^ *shard 2/3: [0-9]* streams, \([0-9]*\) trials.*|\1|p' <<< "$out")"
[ -n "$shard2_trials" ] || fail "submit did not show shard 2's trials: $out"
deadline=$((SECONDS + 120))
until [ "$(trials_in "$shard2")" -ge 1 ]; do
  [ $SECONDS -lt $deadline ] || fail "task 2 wrote no trial in 120 s (state $(state "${array}_2"))"
  sleep 0.2
done
[ "$(state "${array}_2")" = RUNNING ] || fail "task 2 is $(state "${array}_2") after its first trial, not RUNNING: nothing to cancel"
set +e
twice="$("$submit" --resubmit 2 --run-dir "$work/run2" 2>&1)"
rc=$?
set -e
{ [ "$rc" = 2 ] && grep -q "shard 2 is still RUNNING" <<< "$twice"; } || fail "a resubmission of the running shard 2 was not refused (exit $rc): $twice"
scancel "${array}_2"
s="$(wait_done "${array}_2" 120)"
[ "$s" = CANCELLED ] || fail "task 2 ended $s after scancel, not CANCELLED"
for k in 1 3; do
  s="$(wait_done "${array}_$k" 300)"
  [ "$s" = COMPLETED ] || fail "task $k ended $s"
done
s="$(wait_done "$merge" 60)"
[ "$s" = CANCELLED ] || fail "the merge job is $s after a cancelled shard, not CANCELLED (its afterok can never be met)"
[ ! -e "$work/run2/merged.db" ] || fail "a merged database exists although shard 2 was cancelled"
cut_at="$(trials_in "$shard2")"
{ [ "$cut_at" -ge 1 ] && [ "$cut_at" -lt "$shard2_trials" ]; } ||
  fail "shard 2 holds $cut_at of its $shard2_trials trials after scancel (expected some, not all)"
step "task 2 cancelled after $cut_at of $shard2_trials trials; the merge job was cancelled"

out="$("$submit" --resubmit 2 --run-dir "$work/run2")"
echo "$out"
array="$(array_of "$out")" merge="$(merge_of "$out")"
s="$(wait_done "$merge" 300)"
[ "$s" = COMPLETED ] || fail "the merge job $merge after the resubmitted shard ended $s (shard 2: $(state "${array}_2"))"
grep -q "(${cut_at} already there)" "$work/run2/logs/shard-2.log" || fail "the resubmitted shard did not continue its $cut_at trials (log: $(grep 'kecra run: suite' "$work/run2/logs/shard-2.log" | tail -1))"
[ "$(records "$work/run2/merged.db")" = "$expected" ] || fail "after the resubmission the merged rows differ from the local run's"
[ -f "$work/run2/cache/merged.db" ] || fail "the per-shard caches were not merged"
"$kecra" llm cache stats --cache "$work/run2/cache/merged.db"
step "the resubmitted shard continued from $cut_at trials; merged rows equal the local run's again"
ok=1
