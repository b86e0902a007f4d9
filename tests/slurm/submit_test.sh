#!/usr/bin/env bash
# scripts/slurm/submit without a cluster: --help, the refusals (a suite that does not exist, more
# shards than streams, a bad count, an unknown option, a resubmission without its run folder or
# of a shard the run does not have), each exit status 2 with a message naming the problem, and
# --dry-run printing the array and the afterok merge it would submit, writing nothing.
# Usage: submit_test.sh KECRA_BINARY
set -euo pipefail
kecra="$(realpath "${1:?usage: submit_test.sh KECRA_BINARY}")"
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
submit="$repo/scripts/slurm/submit"
work="$(mktemp -d /tmp/kecra_submit_test.XXXXXX)"
trap 'rm -rf "$work"' EXIT
cd "$work"
failures=0

# expect STATUS TEXT ARGS...: submit ARGS exits STATUS and its output holds TEXT.
expect() {
  local want="$1" text="$2" got=0 output
  shift 2
  output="$("$submit" "$@" 2>&1)" || got=$?
  if [ "$got" != "$want" ] || ! grep -qF -- "$text" <<< "$output"; then
    echo "FAIL: submit $* exited $got (expected $want) with:"
    # shellcheck disable=SC2001
    sed 's/^/    /' <<< "$output"
    echo "    (expected to contain: $text)"
    failures=$((failures + 1))
  else
    echo "ok: submit $* -> $got, '$text'"
  fi
}

expect 0 "Usage:" --help
expect 0 "--resubmit K[,K...] --run-dir DIR" -h
expect 2 "suite 'no_such_suite' not found" no_such_suite --shards 2 --kecra "$kecra"
expect 2 "suite '$work/missing.yaml' not found" "$work/missing.yaml" --shards 2 --kecra "$kecra"
expect 2 "10 shards for 9 streams: a stream is never split" smoke --shards 10 --kecra "$kecra"
expect 2 "--shards N is required" smoke --kecra "$kecra"
expect 2 "--shards 'three' is not a number" smoke --shards three --kecra "$kecra"
expect 2 "unknown option '--nodes'" smoke --shards 2 --nodes 4
expect 2 "no kecra binary at '$work/nokecra'" smoke --shards 2 --kecra "$work/nokecra"
expect 2 "--resubmit needs --run-dir" --resubmit 2
expect 2 "no run folder at '$work/none'" --resubmit 2 --run-dir "$work/none"
mkdir -p "$work/run"
printf 'KECRA=%q\nKECRA_SUITE_NAME=smoke\nKECRA_SHARDS=3\nKECRA_BASE_URL=\nKECRA_CACHE_PER_SHARD=0\nKECRA_WORKDIR=%q\n' "$kecra" "$work" > "$work/run/run.env"
expect 2 "shard 4 is not one of 1..3 of this run" --resubmit 2,4 --run-dir "$work/run" --dry-run
expect 2 "--resubmit 'two' is not a list of shard numbers" --resubmit two --run-dir "$work/run" --dry-run
expect 0 "would run: sbatch --parsable --job-name kecra-smoke --array 2,3" --resubmit 2,3 --run-dir "$work/run" --dry-run

# A dry run shows both submissions and the division, and writes nothing.
expect 0 "--array 1-3 --cpus-per-task 2" smoke --shards 3 --run-dir "$work/dry" --kecra "$kecra" --dry-run
expect 0 "--dependency afterok:ARRAY_JOB --kill-on-invalid-dep=yes" smoke --shards 3 --run-dir "$work/dry" --kecra "$kecra" --dry-run
expect 0 "9 streams, 18 trials" smoke --shards 3 --run-dir "$work/dry" --kecra "$kecra" --dry-run
expect 0 "shard 3/3: " smoke --shards 3 --run-dir "$work/dry" --kecra "$kecra" --dry-run
expect 0 "--account lab $repo/scripts/slurm/shard.sbatch" smoke --shards 3 --run-dir "$work/dry" --kecra "$kecra" --dry-run -- --account lab
if [ -e "$work/dry" ]; then echo "FAIL: a dry run created $work/dry"; failures=$((failures + 1)); fi

[ "$failures" = 0 ] || { echo "$failures case(s) failed"; exit 1; }
echo "all cases passed"
