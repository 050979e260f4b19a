#!/usr/bin/env bash
# The whole test suite from nothing: dependencies, build, then every test under ctest, then the
# same suite under AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.sh asan, in
# build-asan/). STRATA_NO_SANITIZE=1 stops after the normal suite.
# Real-data tests read ../shared/data (override with STRATA_DATA_DIR) and skip where it is absent.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
(cd "$root/build" && ctest --output-on-failure -j "${STRATA_JOBS:-$(nproc 2>/dev/null || echo 2)}")
[ -n "${STRATA_NO_SANITIZE:-}" ] || "$root/scripts/sanitize.sh" asan
