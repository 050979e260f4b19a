#!/usr/bin/env bash
# The main job: build strata, then build an MLS map and write it with a PLY mesh and a PNG raster
# to out/. Uses the real 3DTK scans where ../shared/data has them (or STRATA_DATA_DIR), and
# otherwise a tilting-laser scan that the program simulates in an analytic room.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
strata="$root/build/apps/strata"
out="${STRATA_OUT:-$root/out}"
mkdir -p "$out"
data="${STRATA_DATA_DIR:-$root/../shared/data}"
if [ -d "$data/3dtk_dat_three_scans" ]; then
  echo "== building the map of the 3DTK scans in $data/3dtk_dat_three_scans"
  "$strata" map build --3dtk "$data/3dtk_dat_three_scans" --out "$out/map.mls"
else
  echo "== no 3DTK scans under $data: scanning an analytic room instead"
  "$strata" map build --synthetic --out "$out/map.mls"
fi
"$strata" map info "$out/map.mls"
"$strata" map export "$out/map.mls" --ply "$out/map.ply" --png "$out/map.png"
