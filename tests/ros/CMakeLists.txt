# ros/ (issue 12): every ROS test starts its own master on a free port (ros_master.hpp), one per
# test process (ros_environment.hpp).
strata_add_test_suite(ros
  SOURCES
    conversions_test.cpp
    scan_messages_test.cpp
    ros_robot_test.cpp
    ros_params_test.cpp
  DEPS strata::ros strata_ros_nodes
)
target_compile_definitions(ros_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
