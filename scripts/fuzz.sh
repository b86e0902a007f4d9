#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang with AddressSanitizer and UBSan) into build-fuzz/, or
# into the folder --build names, and runs each one, starting from its seed corpus under
# fuzz/corpus/ (copied to a scratch folder, so the tree is not written). Each run is bounded by
# --time seconds or --runs inputs; a crash, a sanitizer report, a leak or an input slower than
# --input-timeout seconds fails the script, with the reproducing input kept under
# BUILD/findings/TARGET/. A folder it configures anew gets neither tests nor benchmarks; one that
# exists keeps its settings (build-asan from scripts/sanitize.sh holds the targets already).
# Usage: scripts/fuzz.sh [--build DIR] [--time SECONDS | --runs N] [--input-timeout SECONDS] [TARGET ...]
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build-fuzz"
time_s=30
runs=""
input_timeout=10
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$(realpath -m "$2")"; shift 2 ;;
    --time) time_s="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --input-timeout) input_timeout="$2"; shift 2 ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# //'; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
all=(fuzz_pose_list fuzz_task_list fuzz_llm_bodies fuzz_reference_planner fuzz_yaml_files fuzz_stored_records
     fuzz_operator_feedback)
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")

new_folder=()
[ -f "$build/CMakeCache.txt" ] || new_folder=(-DKECRA_BUILD_TESTS=OFF -DKECRA_BUILD_BENCH=OFF)
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DKECRA_FUZZ=ON "${new_folder[@]}" > /dev/null
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"

export KECRA_DATA_DIR="$here"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=0
for target in "${targets[@]}"; do
  seeds="$here/fuzz/corpus/${target#fuzz_}"
  work="$build/corpus/$target"
  findings="$build/findings/$target"
  rm -rf "$work" && mkdir -p "$work" "$findings"
  limit=(-max_total_time="$time_s")
  [ -n "$runs" ] && limit=(-runs="$runs")
  log="$build/findings/$target.log"
  if "$build/fuzz/$target" "${limit[@]}" -timeout="$input_timeout" -rss_limit_mb=2048 -max_len=65536 \
       -artifact_prefix="$findings/" -print_final_stats=1 "$work" "$seeds" > "$log" 2>&1; then
    echo "fuzz: $target: $(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}') inputs, no crash, no timeout ($(grep -E '^Done|^#.*DONE' "$log" | tail -1))"
  else
    echo "fuzz: $target FAILED; the end of its log ($log):" >&2
    tail -40 "$log" >&2
    failed=1
  fi
done
exit $failed
