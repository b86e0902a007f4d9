#!/usr/bin/env bash
# The suite runner, measured (not a test): wall time of a suite with N workers, trials per
# second, the share of time per stage (from the results database's per-trial stage clocks), the
# largest worker's peak RSS, and the speed-up from 1 worker to N on a smaller suite.
# Usage: bench/runner_bench.sh [suite (default table1)] [jobs (default: nproc)] [trials per category for the speed-up (default 20)]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
kecra="$here/build/bin/kecra"
suite="${1:-table1}"
jobs="${2:-$(nproc)}"
speedup_trials="${3:-20}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

echo "# benchmark: runner_bench"
echo "# host: $(hostname) ($(nproc) cpus, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'))"
echo "# $("$kecra" --version | tr '\n' ' ')"
echo "# suite: $suite, jobs: $jobs"

# Runs SUITE_FILE with JOBS workers into DB; prints its wall seconds.
run() {
  local start end
  start=$(date +%s.%N)
  "$kecra" run "$1" --jobs "$2" --out "$3" --quiet >"$3.table" 2>"$3.log"
  end=$(date +%s.%N)
  awk "BEGIN { printf \"%.1f\", $end - $start }"
}

db="$work/suite.db"
wall=$(run "$suite" "$jobs" "$db")
trials=$(sqlite3 "$db" "SELECT count(*) FROM trials")
echo "wall time: $wall s for $trials trials ($(awk "BEGIN { printf \"%.2f\", $trials / $wall }") trials/s), $(grep -o 'worker peak RSS [0-9]* MiB' "$db.log")"
echo "stage shares of the trials' wall time (sum over workers):"
sqlite3 "$db" "SELECT printf('  %-22s %6.1f s  %5.1f %%', 'total', sum(total_s), 100.0) FROM trials;
  SELECT printf('  %-22s %6.1f s  %5.1f %%', 'physics (mj_step)', sum(physics_s), 100 * sum(physics_s) / sum(total_s)) FROM trials;
  SELECT printf('  %-22s %6.1f s  %5.1f %%', 'rendering', sum(rendering_s), 100 * sum(rendering_s) / sum(total_s)) FROM trials;
  SELECT printf('  %-22s %6.1f s  %5.1f %%', 'perception', sum(perception_s), 100 * sum(perception_s) / sum(total_s)) FROM trials;
  SELECT printf('  %-22s %6.1f s  %5.1f %%', 'planner', sum(planner_s), 100 * sum(planner_s) / sum(total_s)) FROM trials;
  SELECT printf('  %-22s %6.1f s  %5.1f %%', 'memory', sum(memory_s), 100 * sum(memory_s) / sum(total_s)) FROM trials;
  SELECT printf('  %-22s %6.1f s  %5.1f %%', 'database (checkpoints)', sum(database_s), 100 * sum(database_s) / sum(total_s)) FROM trials;
  SELECT printf('  %-22s %6.1f s  %5.1f %%', 'other (IK, executor, operator, setup)',
         sum(total_s - physics_s - rendering_s - perception_s - planner_s - memory_s - database_s),
         100 * sum(total_s - physics_s - rendering_s - perception_s - planner_s - memory_s - database_s) / sum(total_s)) FROM trials;"
echo "per category and mode (mean s per trial):"
sqlite3 "$db" "SELECT printf('  %-13s %-12s %5.2f s', category, mode, avg(total_s)) FROM trials GROUP BY category, mode ORDER BY category, mode"

# The speed-up from 1 worker to $jobs on a smaller copy of the suite's categories and modes.
small="$work/speedup.yaml"
sed -E "s/^(  (single_arm|cross_arm|long_horizon)): [0-9]+/\1: $speedup_trials/; s/^suite: .*/suite: speedup/" "$(dirname "$0")/suites/$suite.yaml" >"$small"
one=$(run "$small" 1 "$work/one.db")
many=$(run "$small" "$jobs" "$work/many.db")
echo "speed-up on $(sqlite3 "$work/one.db" "SELECT count(*) FROM trials") trials: 1 worker $one s, $jobs workers $many s: $(awk "BEGIN { printf \"%.2f\", $one / $many }")x"
