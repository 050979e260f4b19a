#!/usr/bin/env bash
# The shipped launch file as a user runs it (scripts/ros_explore.sh runs the same): roslaunch of
# ros/launch/sim_explore.launch on a master of its own, on a free port, in a closed 2.4 x 2.4 m
# room that the first scans see whole. It must end by itself ("no candidates"), roslaunch must
# exit, and the node's outputs must be there.
# Needs: PACKAGE_PATH (build/ros_package).
set -euo pipefail
work=$(mktemp -d "${TMPDIR:-/tmp}/strata_roslaunch.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "roslaunch_test: $*" >&2; exit 1; }

box() {  # name x0 y0 z0 x1 y1 z1: an axis-aligned static box
  python3 - "$@" <<'PY'
import sys
n, *v = sys.argv[1:]
x0, y0, z0, x1, y1, z1 = map(float, v)
print(f'<model name="{n}"><static>true</static><pose>{(x0+x1)/2} {(y0+y1)/2} {(z0+z1)/2} 0 0 0</pose>'
      f'<link name="link"><collision name="collision"><geometry><box><size>{x1-x0} {y1-y0} {z1-z0}'
      '</size></box></geometry></collision></link></model>')
PY
}
{
  echo '<?xml version="1.0"?><sdf version="1.7"><world name="closet">'
  box floor -1.4 -1.4 -0.2 1.4 1.4 0.0
  box w_e 1.2 -1.4 0.0 1.4 1.4 2.5
  box w_w -1.4 -1.4 0.0 -1.2 1.4 2.5
  box w_n -1.2 1.2 0.0 1.2 1.4 2.5
  box w_s -1.2 -1.4 0.0 1.2 -1.2 2.5
  echo '</world></sdf>'
} > "$work/closet.sdf"

port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_IP=127.0.0.1 ROS_HOME="$work/ros_home"
export ROS_PACKAGE_PATH="$PACKAGE_PATH${ROS_PACKAGE_PATH:+:$ROS_PACKAGE_PATH}"
# The real-robot launch file parses and maps its arguments onto the node.
roslaunch --dump-params strata explore.launch cmd_vel:=/base/cmd_vel speed:=0.5 > "$work/params" 2>&1 ||
  { cat "$work/params" >&2; fail "explore.launch does not parse"; }
grep -q '^/explore/speed: 0.5$' "$work/params" || { cat "$work/params" >&2; fail "explore.launch lost speed"; }

set +e
timeout 600 roslaunch -p "$port" strata sim_explore.launch world:="$work/closet.sdf" \
  real_time_factor:=20 out:="$work/out" > "$work/launch.log" 2>&1
code=$?
set -e
[ "$code" -ne 124 ] || { tail -30 "$work/launch.log" >&2; fail "roslaunch did not end within 600 s"; }
for f in map.mls map.ply trajectory.tum summary.json; do
  [ -s "$work/out/$f" ] || { tail -30 "$work/launch.log" >&2; fail "no $f in the output folder"; }
done
python3 - "$work/out/summary.json" <<'PY' || { tail -30 "$work/launch.log" >&2; exit 1; }
import json, sys
s = json.load(open(sys.argv[1]))
assert s["terminated_reason"] == "no candidates", s
assert s["falls"] == 0 and s["collisions"] == 0, s
assert 1 <= s["scans"] <= 3, s
assert s["patches"] > 400, s  # the floor alone is 576 cells of 0.1 m
PY
grep -q "exploration ended: no candidates" "$work/launch.log" || fail "the node did not log its end"
echo "roslaunch_test: ok (exit $code)"
