#!/usr/bin/env bash
# Installs missing dependencies, then configures and builds strata in build/ (Release, ccache).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_deps.sh"
jobs=${STRATA_JOBS:-$(nproc 2>/dev/null || echo 2)}
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE="${STRATA_BUILD_TYPE:-Release}" "$@" >/dev/null
cmake --build "$root/build" -j "$jobs"
