#!/usr/bin/env bash
# strata build-map end to end: exact exit codes and one-line errors, bad logs and trajectories
# named by file and line, --print-config loading back, and runs killed (SIGKILL) or interrupted
# (SIGINT, SIGTERM) part-way, which must leave every output absent or complete. Prints
# "N passed, M failed" and exits non-zero on any failure.
set -u
: "${STRATA:?set STRATA to the strata binary}" "${CHECK:?set CHECK to check_outputs}" "${SRC:?set SRC to the source tree}"
data="${STRATA_DATA_DIR:-${STRATA_DATA_DIR_DEFAULT:-}}"
# shellcheck source=../apps/build_map_expect.sh
source "$(dirname "$0")/build_map_expect.sh"

# A drive through the foyer and the corridor of indoor.sdf: 10 scans.
"$STRATA" sim drive --world "$SRC/data/worlds/indoor.sdf" --robot "$SRC/data/robots/pioneer2at.urdf" \
  --path "4.5,0;4.5,4;4.5,0;10.5,0" --scan-every 2.0 --log "$work/log" >/dev/null 2>&1 || fail "sim drive"
log="$work/log"
scans=$(ls "$log/scans" | wc -l)

# Usage errors: 2.
expect "no arguments" 2 "$STRATA" build-map
expect "no --out" 2 "$STRATA" build-map --log "$log"
expect "no source" 2 "$STRATA" build-map --out "$work/o"
expect "two sources" 2 "$STRATA" build-map --log "$log" --kitti "$log" --out "$work/o"
expect "--trajectory without --pcd" 2 "$STRATA" build-map --log "$log" --trajectory "$log/odometry.tum" --out "$work/o"
expect "--pcd without --trajectory" 2 "$STRATA" build-map --pcd "$log/scans" --out "$work/o"
expect "missing folder" 2 "$STRATA" build-map --log "$work/nowhere" --out "$work/o"
expect "bad resolution" 2 "$STRATA" build-map --log "$log" --resolution -1 --out "$work/o"
expect "unknown flag" 2 "$STRATA" build-map --log "$log" --out "$work/o" --bogus
expect "missing config" 2 "$STRATA" build-map --log "$log" --out "$work/o" --config "$work/none.yaml"
[ ! -e "$work/o" ] && pass || fail "a refused command wrote $work/o"

# Configuration errors: 1, naming file, line and key.
printf 'pipeline:\n  loops:\n    serch_radius: 3\n' >"$work/bad.yaml"
expect "unknown config key" 1 "$STRATA" build-map --log "$log" --out "$work/o" --config "$work/bad.yaml"
err_has "unknown config key" "bad.yaml:3: unknown key 'pipeline.loops.serch_radius'"
printf 'pipeline:\n  map:\n    resolution: fine\n' >"$work/bad.yaml"
expect "config type" 1 "$STRATA" build-map --log "$log" --out "$work/o" --config "$work/bad.yaml"
err_has "config type" "bad.yaml:3: pipeline.map.resolution: expected a number, got 'fine'"
printf 'pipeline:\n  loops:\n    search_radius: -4\n' >"$work/bad.yaml"
expect "config value" 1 "$STRATA" build-map --log "$log" --out "$work/o" --config "$work/bad.yaml"
err_has "config value" "bad.yaml:3: invalid pipeline: loops.search_radius must be > 0 m"

# --print-config: the whole configuration, which loads back to itself.
expect "print-config" 0 "$STRATA" build-map --print-config
cp "$work/out" "$work/defaults.yaml"
expect "print-config of a loaded print" 0 "$STRATA" build-map --print-config --config "$work/defaults.yaml"
cmp -s "$work/out" "$work/defaults.yaml" && pass || fail "--print-config does not load back unchanged"
expect "print-config of a log" 0 "$STRATA" build-map --print-config --log "$log"
grep -q '^  use_mcl: true$' "$work/out" && grep -q '^  base_height: 0.1100' "$work/out" && pass ||
  fail "a log with base_height runs MCL at that height"

# Bad logs: 1, naming file and line.
cp -r "$log" "$work/short" && sed -i '$d' "$work/short/odometry.tum"
expect "too few poses" 1 "$STRATA" build-map --log "$work/short" --out "$work/o"
err_has "too few poses" "odometry.tum:$scans: ends after $((scans - 1)) poses"
cp -r "$log" "$work/garbled" && sed -i '5s/^\([^ ]*\) [^ ]*/\1 zero/' "$work/garbled/odometry.tum"
expect "unparsable pose" 1 "$STRATA" build-map --log "$work/garbled" --out "$work/o"
err_has "unparsable pose" "odometry.tum:5:"
mkdir -p "$work/pcd" && cp "$log"/scans/00000[0-4].pcd "$work/pcd/" && head -n 3 "$log/odometry.tum" >"$work/pcd.tum"
expect "pcd trajectory too short" 1 "$STRATA" build-map --pcd "$work/pcd" --trajectory "$work/pcd.tum" --out "$work/o"
err_has "pcd trajectory too short" "pcd.tum:"

# A corrupt scan is named, skipped and counted.
cp -r "$log" "$work/corrupt" && printf 'not a pcd\n' >"$work/corrupt/scans/000003.pcd"
expect "corrupt scan" 0 "$STRATA" build-map --log "$work/corrupt" --out "$work/oc" --no-loops
err_has "corrupt scan" "skipped scan 3: $work/corrupt/scans/000003.pcd"
grep -q '"scans_skipped": 1' "$work/oc/summary.json" && grep -q '"file": "000003.pcd"' "$work/oc/summary.json" &&
  pass || fail "summary.json counts and names the skipped scan"
# None usable: one line, the error (the warnings of the skipped scans wait for a usable one).
cp -r "$log" "$work/allbad" && for f in "$work"/allbad/scans/*.pcd; do printf 'not a pcd\n' >"$f"; done
expect "no usable scan" 1 "$STRATA" build-map --log "$work/allbad" --out "$work/ob"
err_has "no usable scan" "could be read ($scans skipped; the first: $work/allbad/scans/000000.pcd"

# A whole run: every output, complete; the folder is then refused, and --force replaces it.
start=$(date +%s.%N)
expect "build-map" 0 "$STRATA" build-map --log "$log" --out "$work/full"
full_s=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
at() { awk -v t="$full_s" -v f="$1" 'BEGIN { print t * f }'; }  # seconds into a run
"$CHECK" "$work/full" --all >"$work/check" && pass || { fail "outputs of a whole run"; cat "$work/check"; }
expect "map info" 0 "$STRATA" map info "$work/full/map.mls"
expect "report of the graph" 0 "$STRATA" report --graph "$work/full/graph.g2o" --out "$work/rep"
grep -q "\"scans\": $scans," "$work/full/summary.json" && pass || fail "summary.json counts $scans scans"
expect "second run" 1 "$STRATA" build-map --log "$log" --out "$work/full"
err_has "second run" "already holds a run"
expect "forced run" 0 "$STRATA" build-map --log "$log" --out "$work/full" --force --no-register

# Killed with SIGKILL part-way: while scanning, and while writing the outputs (as soon as one
# output appears, the next is being written): every output present is complete.
kill_when() {  # kill_when OUT WHEN: WHEN is a share of a whole run's time, or an output's name
  local out=$1 when=$2 pid
  "$STRATA" build-map --log "$log" --out "$out" >/dev/null 2>&1 &
  pid=$!
  case $when in
    0.*) sleep "$(at "$when")" ;;
    *) until [ -e "$out/$when" ] || ! kill -0 $pid 2>/dev/null; do sleep 0.002; done ;;
  esac
  kill -KILL $pid 2>/dev/null
  wait $pid 2>/dev/null
}
# STRATA_TEST_LEAN=1 (the sanitizer pass) kills at two moments only (map.ply: the rerun below).
moments="0.5 map.mls map.ply map_traversability.png trajectory.tum report.html"
[ -z "${STRATA_TEST_LEAN:-}" ] || moments="0.5 map.ply"
for when in $moments; do
  kill_when "$work/kill_$when" "$when"
  if "$CHECK" "$work/kill_$when" >"$work/check"; then pass; else
    fail "SIGKILL at $when left a broken output"; cat "$work/check"; fi
done
# A rerun into a killed run's folder: refused when it holds an output, fine with --force.
expect "rerun after a kill" 0 "$STRATA" build-map --log "$log" --out "$work/kill_map.ply" --force --no-register
"$CHECK" "$work/kill_map.ply" --all >/dev/null && [ ! -e "$work/kill_map.ply/.scratch" ] && pass ||
  fail "a forced rerun after a kill writes every output and clears the scratch scans"

# SIGINT / SIGTERM: the current scan finishes, every output is written for the scans so far,
# exit 1 with one line.
for sig in INT TERM; do
  out="$work/sig_$sig"
  "$STRATA" build-map --log "$log" --out "$out" >"$work/out" 2>"$work/err" &
  pid=$!
  sleep "$(at 0.4)"
  kill -$sig $pid
  wait $pid
  rc=$?
  done_scans=$(sed -n 's/^  "scans": \([0-9]*\),$/\1/p' "$out/summary.json" 2>/dev/null)
  if [ $rc -eq 1 ] && grep -q "interrupted by SIG$sig after" "$work/err" && "$CHECK" "$out" --all >/dev/null &&
     grep -q '"interrupted": true' "$out/summary.json" && [ -n "$done_scans" ] && [ "$done_scans" -lt "$scans" ]; then
    pass; else fail "SIG$sig: exit $rc, $done_scans of $scans scans"; cat "$work/err"; fi
done

if [ -n "$data" ] && [ -d "$data/3dtk_dat_three_scans" ]; then
  expect "3dtk" 0 "$STRATA" build-map --3dtk "$data/3dtk_dat_three_scans" --out "$work/o3"
  "$CHECK" "$work/o3" --all >/dev/null && grep -q '"mcl": false' "$work/o3/summary.json" &&
    grep -q '"registration_target": "scans"' "$work/o3/summary.json" && pass || fail "3dtk outputs"
else
  echo "skipped: 3DTK run (no 3dtk_dat_three_scans under '$data')"
fi

echo "build-map cli: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
