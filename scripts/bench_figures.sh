#!/usr/bin/env bash
# Runs every benchmark once, one after the other, and writes their tables into one figures file
# (docs/bench_figures.md by default) with the date, the machine and the commit they were measured
# on, so that the README's figures come from one run. Needs only the repository's own build.
#
# Usage: scripts/bench_figures.sh [--quick] [--out FILE] [--build DIR]
#   --quick  fewer repetitions, smaller inputs (minutes instead of most of an hour); the file
#            says so
#   --out    the figures file (default docs/bench_figures.md)
#   --build  the build folder (default build; configured and built by scripts/build.sh when it
#            has no CMakeCache.txt yet, else only the benchmarks are brought up to date)
# STRATA_DATA_DIR points the benchmarks at the shared data (default: ../shared/data).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
quick=0
out="$root/docs/bench_figures.md"
build="$root/build"
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --out) out=$2; shift ;;
    --build) build=$2; shift ;;
    *) echo "bench_figures.sh: unknown argument '$1' (usage: scripts/bench_figures.sh [--quick] [--out FILE] [--build DIR])" >&2
       exit 2 ;;
  esac
  shift
done

benches="mapping_bench registration_bench planning_bench pose_graph_bench mcl_bench sim_bench exploration_bench pipeline_bench limits_bench"
if [ ! -f "$build/CMakeCache.txt" ]; then
  "$root/scripts/build.sh"
fi
# shellcheck disable=SC2086
cmake --build "$build" -j "${STRATA_JOBS:-$(nproc 2>/dev/null || echo 2)}" --target $benches >/dev/null

# The arguments of each benchmark, full and quick. Every side of a comparison shares --repeat.
args_for() {
  if [ "$quick" = 1 ]; then
    case "$1" in
      mapping_bench) echo "--repeat 3" ;;
      registration_bench) echo "--repeat 3" ;;
      planning_bench) echo "--repeat 2 --queries 10" ;;
      pose_graph_bench) echo "--repeat 1" ;;
      mcl_bench) echo "--repeat 5" ;;
      sim_bench) echo "--repeat 3" ;;
      exploration_bench) echo "--repeat 3" ;;
      pipeline_bench) echo "--repeat 1 --scans 20" ;;
      limits_bench) echo "--points 1000000 --patches 500000" ;;
    esac
  else
    case "$1" in
      mapping_bench) echo "--repeat 7" ;;
      registration_bench) echo "--repeat 5" ;;
      pose_graph_bench) echo "--all --repeat 3" ;;
      pipeline_bench) echo "--repeat 3" ;;
      *) echo "" ;;
    esac
  fi
}

runs="$build/bench_figures"
mkdir -p "$runs" "$(dirname "$out")"
tmp="$out.tmp.$$"
trap 'rm -f "$tmp"' EXIT

cpu=$(LC_ALL=C lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -1)
[ -n "$cpu" ] || cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
mem=$(awk '/^MemTotal:/ { printf "%.1f GiB", $2 / 1048576 }' /proc/meminfo)
compiler=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
if [ -n "$(git -C "$root" status --porcelain --untracked-files=no 2>/dev/null)" ]; then commit="$commit (with local changes)"; fi
{
  echo "# Benchmark figures"
  echo
  echo "Written by \`scripts/bench_figures.sh$([ "$quick" = 1 ] && echo " --quick")\`: every benchmark in \`bench/\`, run once"
  echo "each, one after the other; the README's Performance figures are taken from this file."
  [ "$quick" = 1 ] && echo "**Quick mode**: fewer repetitions and smaller inputs than the figures the README quotes."
  echo
  echo "| | |"
  echo "|---|---|"
  echo "| date | $(date -u '+%Y-%m-%d %H:%M UTC') |"
  echo "| commit | $commit |"
  echo "| CPU | ${cpu:-unknown}, $(nproc) cores |"
  echo "| memory | $mem |"
  # shellcheck disable=SC1091
  echo "| system | $(. /etc/os-release 2>/dev/null && echo "$PRETTY_NAME"), Linux $(uname -r) |"
  echo "| compiler, build | $("$compiler" --version 2>/dev/null | head -1), $build_type |"
  echo "| load average at the start | $(cut -d' ' -f1-3 /proc/loadavg) |"
  echo "| data | ${STRATA_DATA_DIR:-the compiled-in default (../shared/data)} |"
  echo
  echo "Timings are wall time unless a table says otherwise. Side-by-side tables (OctoMap, PCL) run"
  echo "both sides with the same inputs, the same number of runs and compare medians; \"cores busy\""
  echo "is process CPU time over wall time (about 1 for one thread)."
} >"$tmp"

status=0
for b in $benches; do
  exe="$build/bench/$b"
  if [ ! -x "$exe" ]; then
    printf '\n## %s\n\nnot built (see bench/CMakeLists.txt)\n' "$b" >>"$tmp"
    continue
  fi
  a=$(args_for "$b")
  echo "bench_figures.sh: $b $a" >&2
  load0=$(cut -d' ' -f1 /proc/loadavg)
  t0=$(date +%s)
  rc=0
  # shellcheck disable=SC2086
  (cd "$runs" && "$exe" $a --json "$runs/$b.json") >"$runs/$b.txt" 2>&1 || rc=$?
  t1=$(date +%s)
  [ "$rc" = 0 ] || status=1
  {
    echo
    echo "## $b"
    echo
    echo "\`build/bench/$b${a:+ $a}\`: $((t1 - t0)) s, load average $load0 at its start$([ "$rc" = 0 ] || echo ", **exit status $rc**")"
    echo
    echo '```'
    cat "$runs/$b.txt"
    echo '```'
  } >>"$tmp"
done
mv "$tmp" "$out"
trap - EXIT
echo "bench_figures.sh: wrote $out (JSON and outputs in $runs)" >&2
exit "$status"
