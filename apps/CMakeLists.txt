# The YAML configuration of every parameter struct (apps/config/): a library so that the tests
# exercise the same code as the program.
add_library(strata_app_config STATIC
  config/visitor.hpp
  config/yaml_config.hpp
  config/yaml_loader.cpp
  config/yaml_printer.cpp
  config/visit_mapping.cpp
  config/visit_estimation.cpp
  config/visit_planning.cpp
  config/visit_sim.cpp
  config/visit_exploration.cpp
  config/stack_config.cpp
  config/tie.hpp
  config/tie.cpp
)
target_include_directories(strata_app_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strata_app_config PUBLIC strata::estimation strata::mapping strata::planning
  strata::exploration strata::sim strata::data PRIVATE yaml-cpp)
strata_configure_target(strata_app_config)

# What build-map (and later explore) runs: progress, interrupts, output folders, the build-map
# run and its outputs.
add_library(strata_app_run STATIC
  run/progress.cpp
  run/interrupt.cpp
  run/peak_memory.cpp
  run/output_folder.cpp
  build_map/build_map_config.cpp
  build_map/build_map_run.cpp
  build_map/build_map_outputs.cpp
  build_map/build_map_summary.cpp
  explore/explore_run.cpp
  explore/explore_outputs.cpp
)
target_include_directories(strata_app_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(strata_app_run PUBLIC strata_app_config strata::exploration strata::estimation
  strata::mapping strata::sim strata::data nlohmann_json::nlohmann_json PRIVATE strata::viewer)
# explore's defaults: the world and the robot shipped in data/.
target_compile_definitions(strata_app_run PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# build-map --rosbag (issue 12) reads bags through strata::ros where ROS 1 is installed.
if(STRATA_HAVE_ROS)
  target_link_libraries(strata_app_run PUBLIC strata::ros)
  target_compile_definitions(strata_app_run PRIVATE STRATA_HAVE_ROS)
endif()
strata_configure_target(strata_app_run)

add_executable(strata
  build_map.cpp
  explore.cpp
  main.cpp
  map_build.cpp
  map_info.cpp
  map_export.cpp
  report.cpp
  robot_info.cpp
  sim.cpp
  plan.cpp
  register.cpp
  view.cpp
  parse_position.hpp
)
target_link_libraries(strata PRIVATE strata_app_run strata_app_config strata::mapping strata::planning strata::estimation strata::data strata::robot strata::sim strata::viewer CLI11::CLI11 nlohmann_json::nlohmann_json)
if(STRATA_HAVE_ROS)
  target_link_libraries(strata PRIVATE strata::ros)
endif()
strata_configure_target(strata)
install(TARGETS strata RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The ROS 1 nodes (issue 12): only with ROS 1 installed (cmake/StrataRos.cmake).
if(STRATA_HAVE_ROS)
  add_subdirectory(ros_nodes)
endif()
