#!/usr/bin/env bash
# strata view as a user runs it: a map, a run folder, and one-line errors with the right exit code.
set -u
: "${STRATA:?set STRATA to the strata binary}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0

check() {  # check NAME EXPECTED_RC COMMAND...: the exit code, and one line on stderr for errors
  local name=$1 want=$2; shift 2
  "$@" >"$work/out" 2>"$work/err"
  local rc=$? lines
  lines=$(wc -l <"$work/err")
  if [ $rc -eq "$want" ] && { [ "$want" = 0 ] || [ "$lines" -eq 1 ]; }; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL: $name (exit $rc, want $want, stderr $lines lines)"; cat "$work/err"
  fi
}

"$STRATA" map build --synthetic --out "$work/room.mls" >/dev/null
check "view a map" 0 "$STRATA" view "$work/room.mls" --out "$work/room.html"
if grep -q 'id="strata-data"' "$work/room.html" && ! grep -q '<script src' "$work/room.html"; then
  passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: the page carries its data and loads nothing"; fi
mkdir -p "$work/run"
cp "$work/room.mls" "$work/run/map.mls"
printf '0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n' >"$work/run/trajectory.tum"
check "view a run folder" 0 "$STRATA" view "$work/run" --out "$work/run.html" --colour traversability
if grep -q '"trajectory":\[0' "$work/run.html"; then passed=$((passed + 1)); else
  failed=$((failed + 1)); echo "FAIL: the run's trajectory is in the page"; fi
mkdir -p "$work/empty"
check "a folder without map.mls" 1 "$STRATA" view "$work/empty" --out "$work/x.html"
if grep -q "empty.*map.mls" "$work/err"; then passed=$((passed + 1)); else
  failed=$((failed + 1)); echo "FAIL: the error names the folder and map.mls"; cat "$work/err"; fi
check "no such input" 1 "$STRATA" view "$work/nowhere.mls" --out "$work/x.html"
check "a bad colouring" 2 "$STRATA" view "$work/room.mls" --out "$work/x.html" --colour rainbow
check "no output" 2 "$STRATA" view "$work/room.mls"
cp "$work/room.mls" "$work/keep.mls"
check "--out onto the map it shows" 1 "$STRATA" view "$work/keep.mls" --out "$work/keep.mls"
if cmp -s "$work/room.mls" "$work/keep.mls"; then passed=$((passed + 1)); else
  failed=$((failed + 1)); echo "FAIL: the map was overwritten"; fi
printf 'decision,scan\n0,zero\n' >"$work/run/decisions.csv"
check "a malformed decisions.csv" 1 "$STRATA" view "$work/run" --out "$work/x.html"
if grep -q "decisions.csv" "$work/err"; then passed=$((passed + 1)); else
  failed=$((failed + 1)); echo "FAIL: the error names decisions.csv"; fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
