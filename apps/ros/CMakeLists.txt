# strata_sim_node (issue 12): the simulator behind the ROS topics of
# ros/include/strata/ros/contract.hpp, the robot side. Built only when ROS 1 is installed.
add_executable(strata_sim_node
  sim_node_main.cpp
  sim_node_config.cpp
  sim_node.cpp
  sim_messages.cpp
)
target_link_libraries(strata_sim_node PRIVATE strata::ros strata::sim strata::robot strata::data)
strata_configure_target(strata_sim_node)
install(TARGETS strata_sim_node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
