# ros/ (issue 12): every ROS test starts its own master on a free port (ros_master.hpp).
strata_add_test_suite(ros
  SOURCES
    conversions_test.cpp
    sim_node_test.cpp
  DEPS strata::ros strata::robot
)
target_compile_definitions(ros_tests PRIVATE STRATA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# sim_node_test.cpp runs the node (apps/ros) as a child process; it skips when the apps are off.
if(TARGET strata_sim_node)
  add_dependencies(ros_tests strata_sim_node)
  target_compile_definitions(ros_tests PRIVATE STRATA_SIM_NODE="$<TARGET_FILE:strata_sim_node>")
endif()
