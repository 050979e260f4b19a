#!/usr/bin/env bash
# Kill trials: starts a long command, kills it with SIGKILL at a random moment of its run, and
# checks that every output it was writing is either absent or complete and loadable; TRIALS
# times per command (default 50). Commands: strata map build (the analytic room), strata
# report (sphere2500 optimised, when ../shared/data or STRATA_DATA_DIR has it), strata
# build-map (a simulated scan log), strata explore (indoor.sdf, 6 scans). Prints a line per
# command: trials, broken outputs found; exits 1 when any output was broken. COMMANDS picks some
# of them (CI runs map-build, report and build-map a few times; cli.explore has its own).
#
#   [COMMANDS="map-build report build-map explore"] bench/kill_trials.sh [TRIALS]
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
strata="${STRATA:-$root/build/apps/strata}"
check="${CHECK:-$root/build/tests/apps/check_outputs}"
trials=${1:-50}
data="${STRATA_DATA_DIR:-$root/../shared/data}"
graph="$data/se_sync_pose_graphs/sphere2500.g2o"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$strata" sim drive --world "$root/data/worlds/indoor.sdf" --robot "$root/data/robots/pioneer2at.urdf" \
  --path "2,0;4,0;4,-2" --scan-every 1.0 --log "$work/log" >/dev/null

# command_of NAME OUT: the command line of NAME writing to OUT
command_of() {
  case $1 in
    map-build) echo "$strata map build --synthetic --out $2/map.mls --ply $2/map.ply --png $2/map.png" ;;
    report) echo "$strata report --graph $graph --optimize --out $2" ;;
    build-map) echo "$strata build-map --log $work/log --out $2" ;;
    explore) echo "$strata explore --max-scans 6 --quiet --out $2" ;;
  esac
}
outputs_ok() {  # outputs_ok NAME OUT
  case $1 in
    map-build) [ ! -e "$2/map.mls" ] || "$strata" map info "$2/map.mls" >/dev/null 2>&1 ;;
    report) { [ ! -e "$2/report.html" ] || grep -q '</html>' "$2/report.html"; } &&
            { [ ! -e "$2/report.json" ] || tr -d ' \n' <"$2/report.json" | tail -c 1 | grep -q '}'; } ;;
    build-map) "$check" "$2" >/dev/null ;;
    explore) "$check" "$2" --explore >/dev/null ;;
  esac
}
status=0
names=""
for name in ${COMMANDS:-map-build report build-map explore}; do
  case $name in
    map-build | build-map | explore) names="$names $name" ;;
    report) if [ -f "$graph" ]; then names="$names report"; else echo "report: skipped, no $graph"; fi ;;
    *) echo "kill_trials.sh: unknown command '$name' (map-build, report, build-map, explore)" >&2; exit 2 ;;
  esac
done
for name in $names; do
  mkdir -p "$work/full_$name"
  start=$(date +%s.%N)
  $(command_of $name "$work/full_$name") >/dev/null 2>&1
  whole=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f", b - a }')
  broken=0
  for ((k = 0; k < trials; k++)); do
    out="$work/${name}_$k"
    mkdir -p "$out"
    $(command_of $name "$out") >/dev/null 2>&1 &
    pid=$!
    sleep "$(awk -v w="$whole" -v r="$RANDOM" 'BEGIN { printf "%.3f", w * r / 32768 }')"
    kill -KILL $pid 2>/dev/null
    wait $pid 2>/dev/null
    outputs_ok $name "$out" || broken=$((broken + 1))
    rm -rf "$out"
  done
  printf '%s: %d trials over a %.1f s run, %d left a broken output\n' "$name" "$trials" "$whole" "$broken"
  [ $broken -eq 0 ] || status=1
done
exit $status
