#!/usr/bin/env bash
# Issue 4's acceptance run: plan across the campus ground truth from (-20, -20) to (20, 20); the
# status must be exact and the OMPL cost within 10 % of the printed Dijkstra optimum.
set -u
: "${STRATA:?set STRATA to the strata binary}" "${WORLD:?set WORLD to campus.sdf}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$STRATA" sim truth --world "$WORLD" --out "$work/truth.mls" >/dev/null || { echo "campus: 0 passed, 1 failed"; exit 1; }
"$STRATA" plan --map "$work/truth.mls" --from -20,-20 --to 20,20 --out "$work/plan" >"$work/out"
rc=$?
cat "$work/out"
dijkstra=$(awk '$1 == "dijkstra" {print $2}' "$work/out")
ompl=$(awk '$1 == "ompl" {print $2}' "$work/out")
if [ $rc -eq 0 ] && grep -q '^status: exact' "$work/out" && [ -n "$dijkstra" ] && [ -n "$ompl" ] &&
   awk -v a="$ompl" -v b="$dijkstra" 'BEGIN { exit !(a <= 1.10 * b && a >= 0.90 * b) }'; then
  echo "campus: 1 passed, 0 failed"
else
  echo "FAIL: expected status exact and OMPL within 10 % of Dijkstra (exit $rc)"
  echo "campus: 0 passed, 1 failed"
  exit 1
fi
