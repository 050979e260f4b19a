# ros/ (issue 12): every ROS test starts its own master on a free port (ros_master.hpp); the bag
# tests need none (rosbag::Bag writes and reads files).
# The bag tests compare build-map's run on a bag with its run on a scan log, so they need the apps.
set(ros_test_sources conversions_test.cpp cloud_points_test.cpp)
set(ros_test_deps strata::ros)
if(TARGET strata_app_run)
  list(APPEND ros_test_sources bag_writer.cpp bag_source_test.cpp line_sweeps_test.cpp)
  list(APPEND ros_test_deps strata_app_run strata::sim strata::robot)
endif()
strata_add_test_suite(ros SOURCES ${ros_test_sources} DEPS ${ros_test_deps})
target_compile_definitions(ros_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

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
