#!/usr/bin/env bash
# Sets up (packages + Release build with warnings as errors, the same configuration as
# scripts/setup.sh, so a build it made is reused, not redone) and runs the whole test suite.
# Usage: scripts/test.sh [extra ctest arguments, e.g. -L smoke]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" -DKECRA_WERROR=ON
ctest --test-dir "$here/build" --output-on-failure -j"$(nproc)" "$@"
