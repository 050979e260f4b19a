strata_add_test_suite(robot
  SOURCES
    robot_model_test.cpp
    scan_pattern_test.cpp
    world_test.cpp
    lidar_test.cpp
    simulated_robot_test.cpp
    ground_truth_test.cpp
    scan_log_test.cpp
  DEPS strata::robot strata::sim strata::mapping strata::data
)
target_compile_definitions(robot_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(STRATA_BUILD_APPS)
  add_test(NAME robot.sim_cli
    COMMAND ${CMAKE_COMMAND} -E env STRATA=$<TARGET_FILE:strata> SRC=${PROJECT_SOURCE_DIR}
            bash ${CMAKE_CURRENT_SOURCE_DIR}/sim_cli_test.sh)
endif()
