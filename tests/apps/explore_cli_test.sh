#!/usr/bin/env bash
# End-to-end checks of `strata explore`: bad input fails before any work with one line, the
# configuration prints and loads back, a small world is explored to the end with every output
# written, and SIGINT ends a run with its outputs and terminated_reason "interrupted".
set -u
: "${STRATA:?set STRATA to the strata binary}"
: "${STRATA_SOURCE:?set STRATA_SOURCE to the source tree}"
: "${CHECK:?set CHECK to check_outputs}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0

source "$(dirname "$0")/cli_check.sh"

box() {  # box NAME X0 Y0 Z0 X1 Y1 Z1: an SDF model of an axis-aligned box
  awk -v n="$1" -v x0="$2" -v y0="$3" -v z0="$4" -v x1="$5" -v y1="$6" -v z1="$7" 'BEGIN {
    printf "<model name=\"%s\"><static>true</static><pose>%g %g %g 0 0 0</pose><link name=\"link\">", n, (x0+x1)/2, (y0+y1)/2, (z0+z1)/2;
    printf "<collision name=\"collision\"><geometry><box><size>%g %g %g</size></box></geometry></collision></link></model>\n", x1-x0, y1-y0, z1-z0 }'
}
{
  echo '<?xml version="1.0"?><sdf version="1.7"><world name="rooms">'
  box floor -2.7 -2.2 -0.2 7.2 2.2 0.0
  box wall_west -2.7 -2.2 0.0 -2.5 2.2 2.5
  box wall_east 7.0 -2.2 0.0 7.2 2.2 2.5
  box wall_north -2.5 2.0 0.0 7.0 2.2 2.5
  box wall_south -2.5 -2.2 0.0 7.0 -2.0 2.5
  box divider_n 2.5 0.6 0.0 2.7 2.0 2.5
  box divider_s 2.5 -2.0 0.0 2.7 -0.6 2.5
  echo '</world></sdf>'
} >"$work/rooms.sdf"
sed '/<gazebo/,/<\/gazebo>/d' "$STRATA_SOURCE/data/robots/pioneer2at.urdf" >"$work/no_laser.urdf"

check "help" 0 "$STRATA" explore --help
check "missing world" 1 "$STRATA" explore --world "$work/nowhere.sdf" --out "$work/a"
check "robot without a laser" 1 "$STRATA" explore --world "$work/rooms.sdf" --robot "$work/no_laser.urdf" --out "$work/a"
check "start off the world" 1 "$STRATA" explore --world "$work/rooms.sdf" --start 50,50,0 --out "$work/a"
check "start inside a wall" 1 "$STRATA" explore --world "$work/rooms.sdf" --start 2.6,1.0,0 --out "$work/a"
check "bad start" 2 "$STRATA" explore --world "$work/rooms.sdf" --start 1,2 --out "$work/a"
check "bad strategy" 2 "$STRATA" explore --strategy bogus --out "$work/a"
check "bad alpha" 2 "$STRATA" explore --alpha 1.5 --out "$work/a"
check "no scans" 2 "$STRATA" explore --max-scans 0 --out "$work/a"
# The message names the value, not the range up to the largest double.
expect "no scans says why" grep -qx "strata: error: --max-scans: must be a number > 0, got '0' (see --help)" "$work/err"
check "negative seed" 2 "$STRATA" explore --seed -1 --out "$work/a"
check "seed beyond 64 bits" 2 "$STRATA" explore --seed 18446744073709551616 --out "$work/a"
expect "the seed's range is named" grep -q "from 0 to 18446744073709551615, got '18446744073709551616'" "$work/err"
printf 'loop:\n  scan_intervall: 3\n' >"$work/typo.yaml"
check "unknown key" 1 "$STRATA" explore --world "$work/rooms.sdf" --config "$work/typo.yaml" --out "$work/a"
grep -q scan_intervall "$work/err"; expect "the error names the key" test $? -eq 0
printf 'loop:\n  max_scans: 0\n' >"$work/bad.yaml"
check "impossible parameter" 1 "$STRATA" explore --world "$work/rooms.sdf" --config "$work/bad.yaml" --out "$work/a"
check "unwritable out" 1 "$STRATA" explore --world "$work/rooms.sdf" --start -1,0,0 --out /proc/strata_explore
expect "nothing written for bad input" test ! -e "$work/a/summary.json"

check "print config" 0 "$STRATA" explore --print-config
cp "$work/out" "$work/config.yaml"
check "config loads back" 0 "$STRATA" explore --config "$work/config.yaml" --print-config
expect "config round trip" cmp -s "$work/out" "$work/config.yaml"

check "explore two rooms" 0 "$STRATA" explore --world "$work/rooms.sdf" --start -1,0,0 --out "$work/run" --quiet --log
for f in map.mls map.ply map_height.png map_traversability.png map_exploration.png trajectory.tum \
         ground_truth.tum metrics.csv decisions.csv paths.json graph.g2o report.html summary.json; do
  expect "run wrote $f" test -s "$work/run/$f"
done
expect "finished by itself" grep -q '"terminated_reason": "no candidates"' "$work/run/summary.json"
for key in distance_m viewpoints scans patches coverage map_rmse_m falls collisions decision_seconds_mean \
           decision_seconds_max localization_ape_m; do
  expect "summary has $key" grep -q "\"$key\"" "$work/run/summary.json"
done
expect "metrics has a row per scan" test "$(($(wc -l <"$work/run/metrics.csv") - 1))" -eq \
  "$(sed -n 's/.*"scans": \([0-9]*\).*/\1/p' "$work/run/summary.json")"
check "refuses an earlier run" 1 "$STRATA" explore --world "$work/rooms.sdf" --start -1,0,0 --out "$work/run"
check "map of the run loads" 0 "$STRATA" map info "$work/run/map.mls"

# --log: the scans as the pipeline got them; build-map with the run's pipeline configuration
# rebuilds the same trajectory from them.
expect "log has the localization lines" test "$(ls "$work/run/log/lines" | wc -l)" -eq \
  "$(sed -n 's/.*"localizations": \([0-9]*\).*/\1/p' "$work/run/summary.json")"
expect "log has a scan per scan" test "$(ls "$work/run/log/scans" | wc -l)" -eq \
  "$(sed -n 's/.*"scans": \([0-9]*\).*/\1/p' "$work/run/summary.json")"
"$STRATA" explore --world "$work/rooms.sdf" --start -1,0,0 --print-config |
  awk '/^pipeline:/ { p = 1 } /^[a-z]/ && !/^pipeline:/ { p = 0 } p' >"$work/pipeline.yaml"
check "build-map rebuilds the run from its log" 0 "$STRATA" build-map --log "$work/run/log" \
  --config "$work/pipeline.yaml" --out "$work/rebuilt"
expect "the rebuilt trajectory is the run's" awk '
  FNR == 1 { file++ } /^#/ { next }
  file == 1 { for (i = 2; i <= 4; i++) a[FNR, i] = $i; n1 = FNR; next }
  { n2 = FNR; for (i = 2; i <= 4; i++) { d = $i - a[FNR, i]; if (d > 1e-6 || d < -1e-6) bad = 1 } }
  END { exit (bad || n1 != n2 || n1 < 2) }' "$work/run/trajectory.tum" "$work/rebuilt/trajectory.tum"
check "--force replaces a run with a log" 0 "$STRATA" explore --world "$work/rooms.sdf" --start -1,0,0 \
  --out "$work/forced" --quiet --max-scans 1 --log
check "--force again, without --log" 0 "$STRATA" explore --world "$work/rooms.sdf" --start -1,0,0 \
  --out "$work/forced" --quiet --max-scans 1 --force
expect "the earlier run's log is gone" test ! -e "$work/forced/log"

# SIGKILL at moments of the run (when an output appears, or after some seconds): every output
# is absent or complete, never half written. STRATA_TEST_LEAN=1 (the sanitizer pass) kills at two
# moments only: each is a whole run again, and the sanitizers see nothing new in the others.
moments="map.mls map_exploration.png metrics.csv report.html 1 3"
[ -z "${STRATA_TEST_LEAN:-}" ] || moments="map.mls 1"
for when in $moments; do
  out="$work/kill_$when"
  "$STRATA" explore --world "$work/rooms.sdf" --start -1,0,0 --out "$out" --quiet >/dev/null 2>&1 &
  pid=$!
  case $when in
    [0-9]*) sleep "$when" ;;
    *) until [ -e "$out/$when" ] || ! kill -0 $pid 2>/dev/null; do sleep 0.002; done ;;
  esac
  kill -KILL $pid 2>/dev/null
  wait $pid 2>/dev/null
  if "$CHECK" "$out" --explore >"$work/check"; then passed=$((passed + 1)); else
    failed=$((failed + 1)); echo "FAIL: SIGKILL at $when left a broken output"; cat "$work/check"; fi
done
check "rerun into a killed run's folder" 0 "$STRATA" explore --world "$work/rooms.sdf" --start -1,0,0 --out "$work/kill_1" --force --quiet
expect "the rerun wrote every output" "$CHECK" "$work/kill_1" --explore --all

# SIGINT: the current step ends, the outputs are written, the exit is non-zero.
"$STRATA" explore --out "$work/int" --quiet >"$work/int.out" 2>"$work/int.err" &
pid=$!
sleep 8
kill -INT $pid
wait $pid
rc=$?
expect "interrupted run exits non-zero" test $rc -ne 0
expect "interrupted run wrote its summary" grep -q '"terminated_reason": "interrupted"' "$work/int/summary.json"
expect "interrupted run wrote its map" test -s "$work/int/map.mls"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
