#!/usr/bin/env bash
#SBATCH --job-name=kecra-merge
# The merge job of a kecra suite run on Slurm (scripts/slurm/submit starts it after every shard
# succeeded): merges RUN_DIR/shards/shard-K-of-N.db into RUN_DIR/merged.db, refusing when a shard
# or a trial is missing, and refusing shards made by different builds or of different suites
# (kecra merge compares each run's suite hash, revision and build). Then Table 1
# (RUN_DIR/table1.md and .csv), the report (RUN_DIR/report.html) and, for per-shard caches,
# RUN_DIR/cache/merged.db. A merge run again (after a resubmitted shard) replaces them.
# Usage (by submit, through sbatch): merge.sbatch RUN_DIR
set -euo pipefail
run_dir="${1:?usage: merge.sbatch RUN_DIR}"
# shellcheck source=/dev/null
source "$run_dir/run.env"
inputs=()
for ((k = 1; k <= KECRA_SHARDS; k++)); do
  db="$run_dir/shards/shard-$k-of-$KECRA_SHARDS.db"
  [ -f "$db" ] || { echo "merge: shard $k has no database ($db): resubmit it (scripts/slurm/submit --resubmit $k --run-dir $run_dir)" >&2; exit 2; }
  inputs+=("$db")
done
echo "kecra merge of suite $KECRA_SUITE_NAME ($KECRA_SHARDS shards): job ${SLURM_JOB_ID:-?} on $(hostname), $(date -u +%Y-%m-%dT%H:%M:%SZ)"
partial="$run_dir/merged.partial.db"
rm -f "$partial" "$partial-wal" "$partial-shm"
"$KECRA" merge --complete "${inputs[@]}" --out "$partial"
rm -f "$run_dir/merged.db" "$run_dir/merged.db-wal" "$run_dir/merged.db-shm"
mv "$partial" "$run_dir/merged.db"
"$KECRA" table "$run_dir/merged.db" --out "$run_dir/table1.md"
"$KECRA" table "$run_dir/merged.db" --format csv --out "$run_dir/table1.csv"
"$KECRA" report "$run_dir/merged.db" --out "$run_dir/report.html"
if [ "$KECRA_CACHE_PER_SHARD" != 0 ]; then
  caches=("$run_dir"/cache/shard-*.db)
  if [ -e "${caches[0]}" ]; then
    rm -f "$run_dir/cache/merged.db" "$run_dir/cache/merged.db-wal" "$run_dir/cache/merged.db-shm"
    "$KECRA" llm cache merge "${caches[@]}" --out "$run_dir/cache/merged.db"
  fi
fi
cat "$run_dir/table1.md"
echo "merged: $run_dir/merged.db; Table 1: $run_dir/table1.md; report: $run_dir/report.html"
