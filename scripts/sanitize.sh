#!/usr/bin/env bash
# Builds the whole project and its tests with AddressSanitizer (LeakSanitizer on) and
# UndefinedBehaviorSanitizer (clang, -DKECRA_SANITIZE=ON) into build-asan/ and runs the test suite
# there, leaving out the tests labelled slow (too long under the sanitizers; tests/CMakeLists.txt
# lists them with the reason), browser (headless Chromium, none of kecra's code runs in it) and
# slurm (shell scripts around whole smoke suites on Slurm; the runner code they drive runs under
# the sanitizers in tests/runner and tests/cli).
# The folder is configured with -DKECRA_FUZZ=ON too, so it also holds the fuzz targets:
# `scripts/fuzz.sh --build build-asan` then compiles nothing again. A sanitizer report fails the
# test it happens in (the process aborts), in the test binaries and in the kecra they start.
# Usage: scripts/sanitize.sh [--build DIR] [--no-tests] [extra ctest arguments, e.g. -R Vocab]
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build-asan"
run_tests=1
ctest_extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$(realpath -m "$2")"; shift 2 ;;
    --no-tests) run_tests=0; shift ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# //'; exit 0 ;;
    *) ctest_extra+=("$1"); shift ;;
  esac
done

# -O1 with line tables only (CMakeLists.txt adds them) rather than -O2 -g: the build takes about
# a sixth less time on CI's two cores, and reports still name files and lines.
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" \
  -DKECRA_SANITIZE=ON -DKECRA_FUZZ=ON -DKECRA_BUILD_TESTS=ON -DKECRA_BUILD_BENCH=OFF > /dev/null
cmake --build "$build" -j"$(nproc)"
[ "$run_tests" -eq 1 ] || exit 0

# The suppressions name third-party code only, each entry with its reason (tests/sanitizers/).
supp="$here/tests/sanitizers"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:check_initialization_order=1:detect_stack_use_after_return=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:abort_on_error=1:suppressions=$supp/ubsan.supp"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" -LE '^(slow|browser|slurm)$' "${ctest_extra[@]}"
