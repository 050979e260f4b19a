#!/usr/bin/env bash
# End-to-end checks of `strata robot` and `strata sim` (issue 3's done-when commands). Prints
# "N passed, M failed" and exits non-zero on any failure.
set -u
: "${STRATA:?set STRATA to the strata binary}"
: "${SRC:?set SRC to the source folder}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
urdf="$SRC/data/robots/pioneer2at.urdf"
indoor="$SRC/data/worlds/indoor.sdf"
campus="$SRC/data/worlds/campus.sdf"

check() {  # check NAME EXPECTED_RC GREP_PATTERN COMMAND...: exit code, one-line errors, output
  local name=$1 want=$2 pattern=$3; shift 3
  "$@" >"$work/out" 2>"$work/err"
  local rc=$? lines ok=1
  lines=$(wc -l <"$work/err")
  if [ "$want" = 0 ]; then
    [ $rc -eq 0 ] || ok=0
    [ -z "$pattern" ] || grep -q -- "$pattern" "$work/out" || ok=0
  else
    { [ $rc -eq "$want" ] && [ "$lines" -eq 1 ]; } || ok=0
    [ -z "$pattern" ] || grep -q -- "$pattern" "$work/err" || ok=0
  fi
  if [ $ok = 1 ]; then passed=$((passed + 1)); else
    failed=$((failed + 1)); echo "FAIL: $name (exit $rc)"; cat "$work/out" "$work/err"; fi
}

check "robot info" 0 "pan joint: pan_joint, tilt joint: tilt_joint" "$STRATA" robot info "$urdf"
check "robot info laser" 0 "181 beams over 180.0 deg" "$STRATA" robot info "$urdf"
printf '<robot name="x"><link name="a"/></robot>\n' >"$work/nolaser.urdf"
check "robot info no laser" 1 "no laser" "$STRATA" robot info "$work/nolaser.urdf"
check "sim scan" 0 "points: 54628" "$STRATA" sim scan --world "$indoor" --robot "$urdf" --at 0,0,0 --out "$work/s.pcd"
[ -s "$work/s.pcd" ] && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAIL: no s.pcd"; }
check "sim scan off the world" 1 "off the world" "$STRATA" sim scan --world "$indoor" --robot "$urdf" --at 100,0,0 --out "$work/x.pcd"
check "sim scan bad pose" 1 "--at" "$STRATA" sim scan --world "$indoor" --robot "$urdf" --at 0,zero,0 --out "$work/x.pcd"
check "sim scan far away" 1 "beyond +-1e9 m" "$STRATA" sim scan --world "$indoor" --robot "$urdf" --at 1e20,0,0 --out "$work/x.pcd"
# One line, where libsdformat and urdfdom printed their own before ours; no stack overflow in
# the XML parsers for a file nested 100,000 deep.
printf '<?xml version="1.0"?>\n<sdf version="1.6"><world name="w"><model name="m"><static>true</static>\n<pose>nan 0 0 0 0 0</pose><link name="l"><collision name="c"><geometry><box><size>1 1 1</size></box></geometry></collision></link></model></world></sdf>\n' >"$work/nan_pose.sdf"
check "a world with a NaN pose" 1 "nan_pose.sdf:3: Error reading element <pose>" "$STRATA" sim truth --world "$work/nan_pose.sdf" --out "$work/x.mls"
python3 -c "print('<sdf version=\"1.6\">' + '<a>' * 100000 + '</a>' * 100000 + '</sdf>')" >"$work/deep.sdf"
check "a world nested too deep" 1 "nested deeper than 256" "$STRATA" sim truth --world "$work/deep.sdf" --out "$work/x.mls"
python3 -c "print('<robot name=\"r\">' + '<a>' * 100000 + '</a>' * 100000 + '</robot>')" >"$work/deep.urdf"
check "a URDF nested too deep" 1 "nested deeper than 256" "$STRATA" robot info "$work/deep.urdf"
check "sim truth" 0 "wrote" "$STRATA" sim truth --world "$campus" --resolution 0.2 --out "$work/t.mls"
check "map info of the truth" 0 "vertical" "$STRATA" map info "$work/t.mls"
check "sim drive" 0 "stop: reached" "$STRATA" sim drive --world "$campus" --robot "$urdf" --path "4,0;4,3" --scan-every 2.0 --log "$work/log"
[ -s "$work/log/sensor.yaml" ] && [ -s "$work/log/scans/000003.pcd" ] && [ -s "$work/log/ground_truth.tum" ] \
  && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAIL: log files missing"; ls -R "$work/log"; }
check "sim drive into the abysm" 0 "stop: fall" "$STRATA" sim drive --world "$campus" --robot "$urdf" --at 8,-13,0 --path "13,-13" --log "$work/log2"
check "sim drive bad path" 1 "--path" "$STRATA" sim drive --world "$campus" --robot "$urdf" --path "4" --log "$work/log3"

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
