# ros/ (issue 12): every ROS test process starts its own master on a free port (ros_master.hpp)
# and initialises roscpp once (ros_environment.hpp); the nodes under test run as child processes
# (node_process.hpp). The bag tests need no master (rosbag::Bag writes and reads files); they
# compare build-map's run on a bag with its run on a scan log, so they need the apps.
set(ros_test_sources conversions_test.cpp cloud_points_test.cpp scan_messages_test.cpp
  ros_robot_test.cpp sim_node_test.cpp)
set(ros_test_deps strata::ros strata::robot)
if(TARGET strata_app_run AND TARGET strata_ros_nodes)
  list(APPEND ros_test_sources bag_writer.cpp bag_source_test.cpp line_sweeps_test.cpp
    node_requests_test.cpp ros_params_test.cpp)
  list(APPEND ros_test_deps strata_app_run strata_ros_nodes strata::sim)
endif()
strata_add_test_suite(ros SOURCES ${ros_test_sources} DEPS ${ros_test_deps})
target_compile_definitions(ros_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET strata_sim_node)
  add_dependencies(ros_tests strata_sim_node)
  target_compile_definitions(ros_tests PRIVATE STRATA_SIM_NODE="$<TARGET_FILE:strata_sim_node>")
endif()

# The whole system over ROS: both nodes as child processes.
if(TARGET strata_sim_node AND TARGET strata_explore_node)
  add_executable(ros_system_tests explore_over_ros_test.cpp)
  target_link_libraries(ros_system_tests PRIVATE strata::ros strata_app_run strata_app_config
    strata::sim nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main
    topic_tools)  # ShapeShifter: subscribing to any type, to count messages
  target_include_directories(ros_system_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(ros_system_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STRATA_DEFAULT_DATA_DIR="${STRATA_DEFAULT_DATA_DIR}"
    STRATA_SIM_NODE="$<TARGET_FILE:strata_sim_node>"
    STRATA_EXPLORE_NODE="$<TARGET_FILE:strata_explore_node>")
  strata_configure_target(ros_system_tests)
  add_dependencies(ros_system_tests strata_sim_node strata_explore_node)
  gtest_discover_tests(ros_system_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ros TIMEOUT 900)
endif()

# strata build-map --rosbag as a user runs it, on a bag written from a simulated scan log.
add_executable(scan_log_to_bag scan_log_to_bag.cpp bag_writer.cpp)
target_link_libraries(scan_log_to_bag PRIVATE strata::ros strata::data strata::mapping)
target_include_directories(scan_log_to_bag PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
strata_configure_target(scan_log_to_bag)
if(TARGET strata)
  add_test(NAME cli.build_map_rosbag
    COMMAND ${CMAKE_COMMAND} -E env STRATA=$<TARGET_FILE:strata> TO_BAG=$<TARGET_FILE:scan_log_to_bag>
            SRC=${PROJECT_SOURCE_DIR} bash ${CMAKE_CURRENT_SOURCE_DIR}/build_map_rosbag_cli_test.sh)
  set_tests_properties(cli.build_map_rosbag PROPERTIES LABELS ros TIMEOUT 600)
endif()

# The shipped launch file through roslaunch (ros/launch/sim_explore.launch).
if(TARGET strata_sim_node AND TARGET strata_explore_node)
  add_test(NAME ros.roslaunch
    COMMAND ${CMAKE_COMMAND} -E env PACKAGE_PATH=${PROJECT_BINARY_DIR}/ros_package
            bash ${CMAKE_CURRENT_SOURCE_DIR}/roslaunch_test.sh)
  set_tests_properties(ros.roslaunch PROPERTIES LABELS ros TIMEOUT 700)
endif()
