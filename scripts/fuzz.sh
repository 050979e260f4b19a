#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (ASan + UBSan) in build-fuzz/ and runs
# one target, or all, for SECONDS each:  scripts/fuzz.sh [TARGET|all] [SECONDS]   (all, 30)
# The corpus grows in build-fuzz/corpus/TARGET (kept between runs); crashing inputs land in
# build-fuzz/artifacts/TARGET/. Seeds: tests/fuzz/seeds/TARGET, its regressions, and (when the
# shared data sets are there, STRATA_DATA_DIR) small pieces of them cut at run time.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
target=${1:-all}
seconds=${2:-30}
build=${STRATA_FUZZ_BUILD:-$root/build-fuzz}
data=${STRATA_DATA_DIR:-$root/../shared/data}
jobs=${STRATA_JOBS:-$(nproc 2>/dev/null || echo 2)}
all=(mls_map g2o pcd threedtk_points threedtk_pose threedtk_frames kitti_bin kitti_poses
     kitti_calib vtk tum scan_log_yaml urdf sdf_world yaml_config)
if [ "$target" = all ]; then targets=("${all[@]}"); else targets=("$target"); fi
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "fuzz.sh: SECONDS must be a whole number >= 1, got '$seconds'" >&2; exit 2
fi
for t in "${targets[@]}"; do
  if [[ ! " ${all[*]} " =~ " $t " ]]; then
    echo "fuzz.sh: unknown target '$t' (targets: ${all[*]})" >&2; exit 2
  fi
done

# STRATA_FUZZ_SKIP_BUILD=1 runs the programs build-fuzz/ already has.
if [ "${STRATA_FUZZ_SKIP_BUILD:-0}" != 1 ]; then
  "$root/scripts/install_deps.sh"
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
    -DCMAKE_CXX_COMPILER=clang++-14 -DSTRATA_FUZZ=ON -DSTRATA_BUILD_TESTS=OFF \
    -DSTRATA_BUILD_BENCH=OFF >/dev/null
  cmake --build "$build" -j "$jobs" --target "${targets[@]/#/fuzz_}"
fi

# Small seeds cut from the shared data sets (never committed): file pieces up to a few KiB.
shared_seeds() {  # <target> <out dir>
  local t=$1 out=$2
  [ -d "$data" ] || return 0
  cut_head() { [ -f "$1" ] && head -c "$2" "$1" >"$out/shared_$(basename "$1")" || true; }
  lines() { [ -f "$1" ] && head -n "$2" "$1" >"$out/shared_$(basename "$1")" || true; }
  case $t in
    g2o) for f in "$data"/se_sync_pose_graphs/*.g2o; do lines "$f" 40; done ;;
    pcd) for f in "$data"/pcl_registration_pairs/*.pcd; do cut_head "$f" 4096; done ;;
    threedtk_points) lines "$data/3dtk_dat_three_scans/scan000.3d" 100 ;;
    threedtk_pose) cut_head "$data/3dtk_dat_three_scans/scan000.pose" 4096 ;;
    threedtk_frames)
      for f in "$data"/3dtk_dat_three_scans/slam6d_2009_frames/*.frames; do lines "$f" 5; done ;;
    kitti_bin) cut_head "$data/kitti00_frames_000000_000001/000000.bin" 1600 ;;
    kitti_poses) cut_head "$data/kitti00_frames_000000_000001/poses_00_first2.txt" 4096 ;;
    kitti_calib) cut_head "$data/kitti00_frames_000000_000001/calib_00.txt" 4096 ;;
    vtk) for f in "$data"/libpointmatcher_three_scans/*.vtk; do lines "$f" 60; done ;;
  esac
}

dict_of() {
  case $1 in
    g2o | pcd | vtk | urdf | scan_log_yaml | yaml_config) echo "$root/tests/fuzz/dict/$1.dict" ;;
    sdf_world) echo "$root/tests/fuzz/dict/sdf.dict" ;;
    tum | threedtk_points | threedtk_pose | threedtk_frames | kitti_poses | kitti_calib)
      echo "$root/tests/fuzz/dict/numbers.dict" ;;
  esac
}

# The inputs are written to files for the readers: tmpfs when there is one, it is faster.
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi
summary=()
failed=0
for t in "${targets[@]}"; do
  corpus=$build/corpus/$t seeds=$build/seeds/$t artifacts=$build/artifacts/$t
  mkdir -p "$corpus" "$artifacts"
  rm -rf "$seeds" && mkdir -p "$seeds"
  while read -r s; do
    [ -n "$s" ] || continue
    if [ -d "$s" ]; then find "$s" -maxdepth 1 -type f -exec cp {} "$seeds/" \;; else cp "$s" "$seeds/"; fi
  done <"$build/tests/fuzz/fuzz_$t.seeds"
  shared_seeds "$t" "$seeds"
  dict=$(dict_of "$t")
  log=$build/fuzz_$t.log
  echo "== fuzz_$t: ${seconds} s"
  rc=0
  "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" ${dict:+-dict="$dict"} \
    "$corpus" "$seeds" >"$log" 2>&1 || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  if [ "$rc" -ne 0 ]; then
    failed=1
    grep -E '^(==[0-9]+==ERROR|SUMMARY|fuzz:|.*runtime error)|Test unit written|terminate' "$log" | head -n 8
    summary+=("$t: FAILED after ${execs:-?} executions (log $log)")
  else
    summary+=("$t: ${execs:-?} executions in ${seconds} s, no crash, corpus $(ls "$corpus" | wc -l) inputs")
  fi
done
printf '%s\n' "${summary[@]}"
exit $failed
