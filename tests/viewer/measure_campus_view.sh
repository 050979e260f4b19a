#!/usr/bin/env bash
# Measures what issue 13 targets: the size of the campus ground truth's view and the time to its
# first frame in headless Chromium (README "Viewing maps and runs"). Not a test: timings vary
# with the machine's load. Usage: tests/viewer/measure_campus_view.sh [SCREENSHOT.png]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
strata="${STRATA:-$root/build/apps/strata}"
chromium="${STRATA_CHROMIUM:-chromium}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
flags=(--headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --disable-quic --no-first-run
       --disable-background-networking --disable-component-update --disable-sync)

"$strata" sim truth --world "$root/data/worlds/campus.sdf" --out "$work/campus.mls" | head -1
"$strata" view "$work/campus.mls" --out "$work/campus.html"
echo "html: $(stat -c %s "$work/campus.html") bytes"
# #timing=1: the page reads a pixel back after its first frame, so the frame is complete when
# it stamps data-first-frame-ms (milliseconds since navigation started).
for i in 1 2 3; do
  start=$(date +%s%N)
  "$chromium" "${flags[@]}" --user-data-dir="$work/profile$i" --window-size=1280,800 --dump-dom \
    "file://$work/campus.html#timing=1" 2>/dev/null >"$work/dom$i.html"
  end=$(date +%s%N)
  echo "run $i: first frame $(grep -o 'data-first-frame-ms="[0-9]*"' "$work/dom$i.html" | grep -o '[0-9]*') ms" \
       "($(grep -o 'data-timing="[^"]*"' "$work/dom$i.html" | cut -d'"' -f2)); browser start to exit $(( (end - start) / 1000000 )) ms"
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
if [ $# -ge 1 ]; then
  "$chromium" "${flags[@]}" --user-data-dir="$work/shot" --window-size=960,600 --virtual-time-budget=3000 \
    --screenshot="$1" "file://$work/campus.html" 2>/dev/null
fi
