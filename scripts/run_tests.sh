#!/usr/bin/env bash
# The whole test suite from nothing: dependencies, build, then every test under ctest.
# Real-data tests read ../shared/data (override with STRATA_DATA_DIR) and skip where it is absent.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
cd "$root/build"
ctest --output-on-failure -j "${STRATA_JOBS:-$(nproc 2>/dev/null || echo 2)}"
