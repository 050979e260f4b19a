#!/usr/bin/env bash
# The test suite under a sanitizer, in a build folder of its own.
#   scripts/sanitize.sh asan   AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer) over
#                              the whole suite in build-asan/ (STRATA_TEST_LEAN=1); CI runs this.
#   scripts/sanitize.sh tsan   ThreadSanitizer over the tests of the parallel parts in build-tsan/;
#                              not run by CI.
# Further arguments go to ctest (e.g. -R Mcl). Fails on a failing test and on any sanitizer
# report, also one from a child process whose exit code a shell test swallowed: every report is
# written to <build>/sanitizer-logs/ and the pass fails when that folder is not empty.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
kind=${1:-}
shift || true
jobs=${STRATA_JOBS:-$(nproc 2>/dev/null || echo 2)}
supp="$root/tests/sanitizers"

case $kind in
  asan)
    build="$root/build-asan"
    # Eigen turns off "malloc is already aligned" under ASan and then frees with its own
    # offset scheme, while PCL's uninstrumented libraries allocate with plain malloc: a
    # pcl::ApproximateVoxelGrid made in libpcl_filters and freed in our code is then a false
    # heap-buffer-overflow. Keep the scheme of the libraries (glibc malloc is 16-byte aligned).
    flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
    if [ "${STRATA_SANITIZE_SCOPE:-ci}" = all ]; then
      # All test executables (the shell tests need the strata program and check_outputs).
      targets=()
      # install.consumer builds a project that links the installed (instrumented) libraries
      # without -fsanitize, so it cannot link; it checks the packaging, which the normal suite
      # covers.
      ctest_args=(-E '^install\.consumer$')
    else
      # CI's scope: the readers and the map (data, mapping), the robot model and the simulator
      # (robot), and the fuzz regression inputs of every reader those libraries hold. The whole
      # suite would take CI past its 30 minutes (about 12 min to build, 12 min to run, cold).
      fuzz=(mls_map pcd threedtk_points threedtk_pose threedtk_frames kitti_bin kitti_poses
            kitti_calib vtk tum scan_log_yaml urdf sdf_world)
      targets=(--target data_tests mapping_tests robot_tests)
      for f in "${fuzz[@]}"; do targets+=("fuzz_${f}_regression"); done
      ctest_args=(-L '^(data|mapping|robot|fuzz)$' -E '^fuzz\.(g2o|yaml_config)$')
    fi
    ;;
  tsan)
    build="$root/build-tsan"
    flags="-fsanitize=thread"
    # The suites holding the parallel code: insertion and ray casting (mapping), the lidar and the
    # ground truth (robot, TBB), traversability (mapping), MCL (estimation), the patch graph
    # (planning) and the exploration layers (exploration), all of them std::thread or TBB loops.
    targets=(--target mapping_tests robot_tests estimation_tests planning_tests exploration_tests)
    ctest_args=(-R '^(InsertScan|Raycast|RaycastGrid|Traversability|PatchIndex|Lidar|GroundTruth|Mcl|PatchGraph|ExplorationLayer|ExplorationRoomScans|InformationGain|Candidates)')
    ;;
  *)
    echo "usage: scripts/sanitize.sh asan|tsan [ctest arguments]" >&2
    exit 2
    ;;
esac

logs="$build/sanitizer-logs"
mkdir -p "$build"
rm -rf "$logs" "$build/tmp"
mkdir -p "$logs" "$build/tmp"
# The test executables run at build time too (gtest_discover_tests), so the options hold for both.
export ASAN_OPTIONS="log_path=$logs/asan:detect_leaks=1:check_initialization_order=1"
export UBSAN_OPTIONS="log_path=$logs/ubsan:print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export TSAN_OPTIONS="log_path=$logs/tsan:halt_on_error=0:history_size=7:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
# The long simulations take their short variants (see tests/test_support.hpp).
export STRATA_TEST_LEAN=1
# Temporary files of the tests go here, apart from a normal suite running at the same time.
export TMPDIR="$build/tmp"

# -O1 and line tables keep the compile time down and the stacks readable; no benchmarks.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Sanitize -DSTRATA_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -g1 -DNDEBUG $flags" -DCMAKE_C_FLAGS_SANITIZE="-O1 -g1 -DNDEBUG $flags" \
  -DCMAKE_EXE_LINKER_FLAGS_SANITIZE="$flags" -DCMAKE_SHARED_LINKER_FLAGS_SANITIZE="$flags" >/dev/null
start=$(date +%s)
cmake --build "$build" -j "$jobs" "${targets[@]}"
echo "strata: $kind build took $(($(date +%s) - start)) s"

start=$(date +%s)
status=0
(cd "$build" && ctest --output-on-failure -j "$jobs" "${ctest_args[@]}" "$@") || status=$?
echo "strata: $kind tests took $(($(date +%s) - start)) s"

if [ -n "$(ls -A "$logs")" ]; then
  echo "strata: $kind reports in $logs:" >&2
  for f in "$logs"/*; do echo "== $f" >&2; cat "$f" >&2; done
  status=1
fi
exit $status
