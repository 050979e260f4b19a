#!/usr/bin/env bash
# End-to-end checks of the strata program. Prints "N passed, M failed" and exits non-zero on any
# failure.
set -u
: "${STRATA:?set STRATA to the strata binary}"
data="${STRATA_DATA_DIR:-${STRATA_DATA_DIR_DEFAULT:-}}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0

source "$(dirname "$0")/cli_check.sh"

check "help" 0 "$STRATA" --help
check "map build help" 0 "$STRATA" map build --help
check "unknown subcommand" 2 "$STRATA" frobnicate
check "unknown flag" 2 "$STRATA" map build --synthetic --out "$work/x.mls" --bogus
check "missing source" 2 "$STRATA" map build --out "$work/x.mls"
check "missing folder" 2 "$STRATA" map build --3dtk "$work/nowhere" --out "$work/x.mls"
check "missing map" 2 "$STRATA" map info "$work/nowhere.mls"
check "bad resolution" 1 "$STRATA" map build --synthetic --resolution -1 --out "$work/x.mls"
check "synthetic build" 0 "$STRATA" map build --synthetic --out "$work/s.mls"
check "info" 0 "$STRATA" map info "$work/s.mls"
if grep -q '^patches: [1-9][0-9]*$' "$work/out"; then passed=$((passed + 1)); else
  failed=$((failed + 1)); echo "FAIL: info prints a 'patches: N' line"; fi
check "info json" 0 "$STRATA" map info --json "$work/s.mls"
check "export" 0 "$STRATA" map export "$work/s.mls" --ply "$work/s.ply" --png "$work/s.png"
check "export needs an output" 1 "$STRATA" map export "$work/s.mls"
head -c 5000 "$work/s.mls" >"$work/t.mls"
check "truncated map" 1 "$STRATA" map info "$work/t.mls"
if grep -q "t.mls" "$work/err"; then passed=$((passed + 1)); else
  failed=$((failed + 1)); echo "FAIL: the error names the truncated file"; fi
printf 'not a map at all' >"$work/junk.mls"
check "junk map" 1 "$STRATA" map info "$work/junk.mls"

check "traversability export" 0 "$STRATA" map export "$work/s.mls" --traversability "$work/t.png"
check "plan" 0 "$STRATA" plan --map "$work/s.mls" --from 1,0 --to -1,-2 --out "$work/plan"
if grep -q '^dijkstra [0-9.]*$' "$work/out" && grep -q '"status": "exact"' "$work/plan/path.json" &&
   [ -s "$work/plan/path.png" ]; then passed=$((passed + 1)); else
  failed=$((failed + 1)); echo "FAIL: plan prints the dijkstra optimum and writes an exact path.json and path.png"; fi
check "plan off the map" 1 "$STRATA" plan --map "$work/s.mls" --from 9,0 --to -1,-2 --out "$work/plan"
if grep -q "nearest traversable patch" "$work/err"; then passed=$((passed + 1)); else
  failed=$((failed + 1)); echo "FAIL: the off-map error names the nearest traversable patch"; fi
check "plan bad position" 1 "$STRATA" plan --map "$work/s.mls" --from 1,x --to -1,-2 --out "$work/plan"
check "plan position with a trailing comma" 1 "$STRATA" plan --map "$work/s.mls" --from 1,0, --to -1,-2 --out "$work/plan"
check "plan for ever" 1 "$STRATA" plan --map "$work/s.mls" --from 1,0 --to -1,-2 --planner rrtstar --time 1e300 --out "$work/plan"
if grep -q "got 1e+300" "$work/err"; then passed=$((passed + 1)); else
  failed=$((failed + 1)); echo "FAIL: the time limit's error gives the value short"; cat "$work/err"; fi
"$STRATA" plan --map "$work/s.mls" --from 1,0 --to 3,0 --out "$work/plan" >"$work/out" 2>&1
rc=$?
if [ $rc -eq 3 ] && grep -q '"status": "no path"' "$work/plan/path.json"; then passed=$((passed + 1)); else
  failed=$((failed + 1)); echo "FAIL: an unreachable goal exits 3 with status 'no path' (exit $rc)"; cat "$work/out"; fi

check "report help" 0 "$STRATA" report --help
printf 'VERTEX_SE2 0 0 0 0\nVERTEX_SE2 1 1 0 0\nEDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\nEDGE_SE2 0 1 1 0 zero 1 0 0 1 0 1\n' >"$work/bad.g2o"
check "report on a corrupt graph" 1 "$STRATA" report --graph "$work/bad.g2o" --out "$work/r"
if grep -q "bad.g2o:4:" "$work/err"; then passed=$((passed + 1)); else
  failed=$((failed + 1)); echo "FAIL: the g2o error names file and line"; fi
check "report bad cost" 1 "$STRATA" report --graph "$work/bad.g2o" --cost bogus --out "$work/r"
check "report --align without a ground truth" 2 "$STRATA" report --graph "$work/bad.g2o" --align --out "$work/r"
if [ -n "$data" ] && [ -f "$data/se_sync_pose_graphs/intel.g2o" ]; then
  check "report intel" 0 "$STRATA" report --graph "$data/se_sync_pose_graphs/intel.g2o" --optimize --cost chordal --out "$work/r"
  if [ -s "$work/r/report.json" ] && [ -s "$work/r/report.html" ] && grep -q '"se_sync_objective"' "$work/r/report.json"; then
    passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: report writes report.json and report.html"; fi
fi

check "register help" 0 "$STRATA" register --help
printf 'not a cloud' >"$work/junk.pcd"
check "register junk" 1 "$STRATA" register --source "$work/junk.pcd" --target "$work/junk.pcd"
# Bad input is one line and exit 1 (3 is for a registration that ran and failed), never a
# library's abort: PCL asserted on the points a guess 1e300 m away moved to infinity.
printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\nnan nan nan\n' >"$work/nan.pcd"
printf 'VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 0 0\n0 1 0\n' >"$work/two.pcd"
check "register a cloud of NaN" 1 "$STRATA" register --source "$work/nan.pcd" --target "$work/two.pcd"
if grep -q "nan.pcd: no finite point" "$work/err"; then passed=$((passed + 1)); else
  failed=$((failed + 1)); echo "FAIL: the error names the cloud without points"; cat "$work/err"; fi
check "register from a guess far away" 1 "$STRATA" register --source "$work/two.pcd" --target "$work/two.pcd" --init 1e300,0,0,0,0,0
check "register with a NaN range" 2 "$STRATA" register --source "$work/two.pcd" --target "$work/two.pcd" --min-range nan
if [ -n "$data" ] && [ -d "$data/fast_gicp_scan_pair" ]; then
  check "register fast_gicp" 0 "$STRATA" register --source "$data/fast_gicp_scan_pair/251371071.pcd" \
    --target "$data/fast_gicp_scan_pair/251370668.pcd"
  if grep -q '"status": *"converged"' "$work/out"; then passed=$((passed + 1)); else
    failed=$((failed + 1)); echo "FAIL: register prints a converged JSON verdict"; cat "$work/out"; fi
fi

if [ -n "$data" ] && [ -d "$data/3dtk_dat_three_scans" ]; then
  check "3dtk build" 0 "$STRATA" map build --3dtk "$data/3dtk_dat_three_scans" --out "$work/m.mls"
  check "3dtk info" 0 "$STRATA" map info "$work/m.mls"
  mkdir -p "$work/bad3d" && printf '1 2 3\n4 5 six\n' >"$work/bad3d/scan000.3d" && printf '0 0 0\n0 0 0\n' >"$work/bad3d/scan000.pose"
  check "malformed 3dtk" 1 "$STRATA" map build --3dtk "$work/bad3d" --out "$work/b.mls"
  if grep -q "scan000.3d:2:" "$work/err"; then passed=$((passed + 1)); else
    failed=$((failed + 1)); echo "FAIL: the 3dtk error names file and line"; fi
else
  echo "skipped: 3DTK checks (no 3dtk_dat_three_scans under '$data')"
fi

echo "cli: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
