# Benchmarks: separate executables, side by side with the peers (OctoMap, PCL) where there is one.

# strata_add_bench(<name> SOURCES ... DEPS ...): one benchmark program that knows where the shared
# data and the source tree are (STRATA_DATA_DIR overrides the data path at run time).
function(strata_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} bench_flags.hpp bench_threads.hpp bench_timer.hpp)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE
    STRATA_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  strata_configure_target(${name})
endfunction()

strata_add_bench(mapping_bench SOURCES mapping_bench.cpp
  DEPS strata::mapping strata::data strata_octomap)
strata_add_bench(planning_bench SOURCES planning_bench.cpp planning_bench_maps.hpp
  DEPS strata::planning strata::sim strata::mapping strata::data)
# Issue 11's limits: a 10-million-point scan, a 5-million-patch map saved, loaded and planned on.
strata_add_bench(limits_bench SOURCES limits_bench.cpp
  DEPS strata::planning strata::mapping strata::data)
strata_add_bench(pose_graph_bench SOURCES pose_graph_bench.cpp
  DEPS strata::estimation strata::data)
strata_add_bench(sim_bench SOURCES sim_bench.cpp
  DEPS strata::sim strata::robot strata::mapping strata::data)
strata_add_bench(exploration_bench SOURCES exploration_bench.cpp
  DEPS strata::exploration strata::sim strata::robot strata::mapping strata::data)
strata_add_bench(mcl_bench SOURCES mcl_bench.cpp
  DEPS strata::estimation strata::mapping strata::data)
strata_add_bench(registration_bench SOURCES registration_bench.cpp
  DEPS strata::estimation strata::data strata_pcl)
# Issue 5's estimation benchmark in one run: the three benchmarks above as parts of one program.
strata_add_bench(estimation_bench
  SOURCES estimation_bench.cpp estimation_bench_pose_graph.cpp estimation_bench_mcl.cpp
          estimation_bench_registration.cpp
  DEPS strata::estimation strata::mapping strata::data strata_pcl)

# PCL's GICP inlines Eigen::umeyama here too (see estimation/CMakeLists.txt): a false -Warray-bounds.
set_source_files_properties(registration_bench.cpp estimation_bench_registration.cpp
  PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
# Issue 8's mapping-pipeline benchmark, configured per source as strata build-map configures it.
if(STRATA_BUILD_APPS)
  strata_add_bench(pipeline_bench
    SOURCES pipeline_bench.cpp pipeline_bench_campus.cpp pipeline_bench_layers.cpp pipeline_bench.hpp
    DEPS strata_app_run strata::estimation strata::sim strata::robot strata::mapping strata::data)
endif()
# Issue 9's scan target against the laser's reach: the fewest scans any run could cover with.
strata_add_bench(coverage_bound SOURCES coverage_bound.cpp
  DEPS strata::exploration strata::sim strata::robot strata::mapping strata::data)
