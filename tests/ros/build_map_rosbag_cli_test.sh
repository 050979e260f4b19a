#!/usr/bin/env bash
# strata build-map --rosbag end to end: a simulated log written into a bag builds the map the log
# builds; a missing topic or frame, a file that is no bag and usage errors exit non-zero with one
# line. Prints "N passed, M failed" and exits non-zero on any failure.
set -u
: "${STRATA:?set STRATA to the strata binary}" "${TO_BAG:?set TO_BAG to scan_log_to_bag}" "${SRC:?set SRC to the source tree}"
# shellcheck source=../apps/build_map_expect.sh
source "$(dirname "$0")/../apps/build_map_expect.sh"
patches() { sed -n 's/^  "patches": \([0-9]*\),$/\1/p' "$1/summary.json"; }

"$STRATA" sim drive --world "$SRC/data/worlds/indoor.sdf" --robot "$SRC/data/robots/pioneer2at.urdf" \
  --path "4.5,0;4.5,3" --scan-every 1.5 --log "$work/log" >/dev/null 2>&1 || fail "sim drive"
"$TO_BAG" "$work/log" "$work/run.bag" || fail "scan_log_to_bag"
bag="$work/run.bag"

# The same map as the log, with odometry from the topic and from tf alone.
expect "log" 0 "$STRATA" build-map --log "$work/log" --out "$work/o_log" --no-loops
expect "bag, odometry topic" 0 "$STRATA" build-map --rosbag "$bag" --cloud-topic /cloud --odom-topic odom \
  --out "$work/o_bag" --no-loops
expect "bag, tf" 0 "$STRATA" build-map --rosbag "$bag" --cloud-topic cloud --out "$work/o_tf" --no-loops
want=$(patches "$work/o_log")
[ -n "$want" ] && [ "$(patches "$work/o_bag")" = "$want" ] && [ "$(patches "$work/o_tf")" = "$want" ] && pass ||
  fail "patches: log $want, bag $(patches "$work/o_bag"), tf $(patches "$work/o_tf")"
grep -q '"format": "rosbag"' "$work/o_bag/summary.json" && grep -q '"mcl": true' "$work/o_bag/summary.json" &&
  pass || fail "summary.json names the bag source and runs MCL (base_footprint in tf)"
expect "print-config" 0 "$STRATA" build-map --print-config --rosbag "$bag" --cloud-topic /cloud
grep -q '^  use_mcl: true$' "$work/out" && pass || fail "--print-config of a bag runs MCL"

# One-line errors naming the bag and what it lacks: 1.
expect "missing topic" 1 "$STRATA" build-map --rosbag "$bag" --cloud-topic /points --out "$work/o"
err_has "missing topic" "run.bag: --cloud-topic topic '/points' is not in the bag (its sensor_msgs/PointCloud2 topics: /cloud)"
expect "wrong type" 1 "$STRATA" build-map --rosbag "$bag" --scan-topic /cloud --out "$work/o"
err_has "wrong type" "'/cloud' holds sensor_msgs/PointCloud2, not sensor_msgs/LaserScan"
expect "missing frame" 1 "$STRATA" build-map --rosbag "$bag" --cloud-topic /cloud --base-frame chassis --out "$work/o"
err_has "missing frame" "frame 'chassis' (the base frame) is never in the bag's tf"
printf 'not a bag\n' >"$work/notes.bag"
expect "not a bag" 1 "$STRATA" build-map --rosbag "$work/notes.bag" --cloud-topic /cloud --out "$work/o"
err_has "not a bag" "notes.bag: not a readable ROS bag"
[ ! -e "$work/o/summary.json" ] && pass || fail "a refused bag wrote outputs"

# Usage errors: 2.
expect "missing bag" 2 "$STRATA" build-map --rosbag "$work/none.bag" --cloud-topic /cloud --out "$work/o"
expect "no topic" 2 "$STRATA" build-map --rosbag "$bag" --out "$work/o"
err_has "no topic" "--rosbag needs one of --cloud-topic T and --scan-topic T"
expect "two topics" 2 "$STRATA" build-map --rosbag "$bag" --cloud-topic a --scan-topic b --out "$work/o"
expect "topic without a bag" 2 "$STRATA" build-map --log "$work/log" --cloud-topic /cloud --out "$work/o"
expect "bag and log" 2 "$STRATA" build-map --log "$work/log" --rosbag "$bag" --cloud-topic /cloud --out "$work/o"

echo "build-map rosbag cli: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
