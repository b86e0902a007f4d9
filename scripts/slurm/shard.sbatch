#!/usr/bin/env bash
#SBATCH --job-name=kecra-shard
# One shard of a kecra suite: the job-array task that scripts/slurm/submit made for it. Runs
# `kecra run` on shard SLURM_ARRAY_TASK_ID of the run's N into RUN_DIR/shards/shard-K-of-N.db,
# always with --resume: a first start creates the database, a resubmitted task continues it
# (the trials it holds are kept, the rest run). scancel sends SIGTERM first: kecra finishes the
# trials in flight, writes them and exits, so nothing is lost but the trials not yet started.
# Usage (by submit, through sbatch): shard.sbatch RUN_DIR
set -euo pipefail
run_dir="${1:?usage: shard.sbatch RUN_DIR}"
# shellcheck source=/dev/null
source "$run_dir/run.env"
k="${SLURM_ARRAY_TASK_ID:?shard.sbatch runs as a task of a job array (sbatch --array)}"
args=(run "$run_dir/suite.yaml" --shard "$k/$KECRA_SHARDS" --out "$run_dir/shards/shard-$k-of-$KECRA_SHARDS.db" --resume
      --jobs "${SLURM_CPUS_PER_TASK:-1}")
[ -z "$KECRA_BASE_URL" ] || args+=(--base-url "$KECRA_BASE_URL")
[ "$KECRA_CACHE_PER_SHARD" = 0 ] || args+=(--llm-cache "$run_dir/cache/shard-$k.db")
echo "kecra shard $k/$KECRA_SHARDS of suite $KECRA_SUITE_NAME: job ${SLURM_ARRAY_JOB_ID:-?}_$k on $(hostname), $(date -u +%Y-%m-%dT%H:%M:%SZ)"
"$KECRA" --version | head -1
exec "$KECRA" "${args[@]}"
