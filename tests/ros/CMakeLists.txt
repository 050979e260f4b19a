# ros/ (issue 12): every ROS test process starts its own master on a free port (ros_master.hpp)
# and initialises roscpp once (ros_environment.hpp); the nodes under test run as child processes
# (node_process.hpp).
strata_add_test_suite(ros
  SOURCES
    conversions_test.cpp
    scan_messages_test.cpp
    ros_robot_test.cpp
    ros_params_test.cpp
    sim_node_test.cpp
  DEPS strata::ros strata::robot strata_ros_nodes
)
target_compile_definitions(ros_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET strata_sim_node)
  add_dependencies(ros_tests strata_sim_node)
  target_compile_definitions(ros_tests PRIVATE STRATA_SIM_NODE="$<TARGET_FILE:strata_sim_node>")
endif()

# The whole system over ROS: both nodes as child processes.
if(TARGET strata_sim_node AND TARGET strata_explore_node)
  add_executable(ros_system_tests explore_over_ros_test.cpp)
  target_link_libraries(ros_system_tests PRIVATE strata::ros strata_app_run strata_app_config
    strata::sim nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  target_include_directories(ros_system_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(ros_system_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STRATA_DEFAULT_DATA_DIR="${STRATA_DEFAULT_DATA_DIR}"
    STRATA_SIM_NODE="$<TARGET_FILE:strata_sim_node>"
    STRATA_EXPLORE_NODE="$<TARGET_FILE:strata_explore_node>")
  strata_configure_target(ros_system_tests)
  add_dependencies(ros_system_tests strata_sim_node strata_explore_node)
  gtest_discover_tests(ros_system_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ros TIMEOUT 900)
endif()
