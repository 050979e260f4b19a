#!/usr/bin/env bash
# The main job: build strata, then let the simulated Pioneer explore the indoor world
# (data/worlds/indoor.sdf) by itself until no candidate viewpoint is left. Writes the map, the
# pictures, the trajectories, the metrics and report.html to out/explore (STRATA_OUT=DIR
# writes elsewhere); further arguments go to `strata explore` (see `strata explore --help`).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
out="${STRATA_OUT:-$root/out}/explore"
"$root/build/apps/strata" explore --out "$out" --force "$@"
