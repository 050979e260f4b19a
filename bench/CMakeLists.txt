# Benchmarks: separate executables, side by side with the peers (OctoMap here).
add_executable(mapping_bench mapping_bench.cpp bench_timer.hpp)
target_link_libraries(mapping_bench PRIVATE strata::mapping strata::data strata_octomap
  nlohmann_json::nlohmann_json)
target_compile_definitions(mapping_bench PRIVATE
  STRATA_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
strata_configure_target(mapping_bench)

add_executable(planning_bench planning_bench.cpp bench_timer.hpp)
target_link_libraries(planning_bench PRIVATE strata::planning strata::mapping strata::data
  nlohmann_json::nlohmann_json)
strata_configure_target(planning_bench)

add_executable(pose_graph_bench pose_graph_bench.cpp bench_timer.hpp)
target_link_libraries(pose_graph_bench PRIVATE strata::estimation strata::data nlohmann_json::nlohmann_json)
target_compile_definitions(pose_graph_bench PRIVATE
  STRATA_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
strata_configure_target(pose_graph_bench)

add_executable(sim_bench sim_bench.cpp bench_timer.hpp)
target_link_libraries(sim_bench PRIVATE strata::sim strata::robot strata::mapping strata::data
  nlohmann_json::nlohmann_json)
target_compile_definitions(sim_bench PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
strata_configure_target(sim_bench)

add_executable(mcl_bench mcl_bench.cpp bench_timer.hpp)
target_link_libraries(mcl_bench PRIVATE strata::estimation strata::mapping strata::data
  nlohmann_json::nlohmann_json)
strata_configure_target(mcl_bench)

add_executable(registration_bench registration_bench.cpp bench_timer.hpp)
target_link_libraries(registration_bench PRIVATE strata::estimation strata::data strata_pcl
  nlohmann_json::nlohmann_json)
target_compile_definitions(registration_bench PRIVATE
  STRATA_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
strata_configure_target(registration_bench)

# Issue 5's estimation benchmark in one run: the three benchmarks above as parts of one program.
add_executable(estimation_bench estimation_bench.cpp estimation_bench_pose_graph.cpp
  estimation_bench_mcl.cpp estimation_bench_registration.cpp bench_timer.hpp)
target_link_libraries(estimation_bench PRIVATE strata::estimation strata::mapping strata::data
  strata_pcl nlohmann_json::nlohmann_json)
target_compile_definitions(estimation_bench PRIVATE
  STRATA_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
strata_configure_target(estimation_bench)

# PCL's GICP inlines Eigen::umeyama here too (see estimation/CMakeLists.txt): a false -Warray-bounds.
set_source_files_properties(registration_bench.cpp estimation_bench_registration.cpp
  PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
