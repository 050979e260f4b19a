#!/usr/bin/env bash
# The exploration strategies side by side (issue: "bench and comparison"): paper, nearest-frontier
# and max-gain on the same worlds with the same seeds, one `strata explore` run each, and a
# Markdown table of distance, scans, viewpoints, coverage (and the distance and scans at which
# coverage first reached 0.95), map error, localization error and compute.
#
#   bench/explore_compare.sh [WORLD.sdf ...]      # default: data/worlds/indoor.sdf
#   SEEDS="1 2 3" STRATEGIES="paper nearest-frontier max-gain" OUT=/tmp/compare bench/explore_compare.sh
#   REUSE=1 ...: tabulate the runs already in OUT instead of running them again
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
strata="${STRATA:-$root/build/apps/strata}"
# A copy, so that a rebuild during the comparison neither breaks a run nor mixes two builds.
copy=$(mktemp -d)
trap 'rm -rf "$copy"' EXIT
cp "$strata" "$copy/strata"
strata="$copy/strata"
out="${OUT:-$root/out/explore_compare}"
seeds="${SEEDS:-1 2 3}"
strategies="${STRATEGIES:-paper nearest-frontier max-gain}"
worlds=("$@")
[ ${#worlds[@]} -gt 0 ] || worlds=("$root/data/worlds/indoor.sdf")
mkdir -p "$out"
field() { sed -n "s/.*\"$1\": \"\{0,1\}\([^\",]*\)\"\{0,1\},\{0,1\}$/\1/p" "$2" | head -1; }
echo "| world | strategy | seed | end | distance [m] | scans | viewpoints | coverage | 0.95 reached at | map RMSE [m] | APE [m] | decision mean / max [s] | compute [s] |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for world in "${worlds[@]}"; do
  name=$(basename "$world" .sdf)
  for strategy in $strategies; do
    for seed in $seeds; do
      dir="$out/$name-$strategy-$seed"
      s="$dir/summary.json"
      # A run that ends in a fall or a collision exits 1 but is a result all the same.
      if [ -z "${REUSE:-}" ] || [ ! -s "$s" ]; then
        "$strata" explore --world "$world" --strategy "$strategy" --seed "$seed" --out "$dir" --force --quiet >/dev/null || true
      fi
      at=$(awk -F, 'NR > 1 && $6 >= 0.95 { printf "%.1f m, %d scans", $2, $3; found = 1; exit } END { if (!found) printf "not reached" }' "$dir/metrics.csv")
      printf '| %s | %s | %s | %s | %.1f | %s | %s | %.3f | %s | %.3f | %.3f | %.2f / %.2f | %.1f |\n' \
        "$name" "$strategy" "$seed" "$(field terminated_reason "$s")" "$(field distance_m "$s")" "$(field scans "$s")" \
        "$(field viewpoints "$s")" "$(field coverage "$s")" "$at" "$(field map_rmse_m "$s")" \
        "$(field localization_ape_m "$s")" "$(field decision_seconds_mean "$s")" "$(field decision_seconds_max "$s")" \
        "$(field compute_seconds "$s")"
    done
  done
done
