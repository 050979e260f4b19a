# The ROS 1 nodes (issue 12), built when ROS is installed (cmake/StrataRos.cmake). What the
# nodes share and the tests exercise is a library; each node is one main file.
add_library(strata_ros_nodes STATIC
  explore_node_outputs.cpp
  node_requests.cpp
  ros_params.cpp
)
target_include_directories(strata_ros_nodes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(strata_ros_nodes PUBLIC strata_app_run strata_app_config strata::ros
  strata::exploration strata::mapping strata::data PRIVATE nlohmann_json::nlohmann_json yaml-cpp)
strata_configure_target(strata_ros_nodes)

add_executable(strata_explore_node explore_node.cpp)
target_link_libraries(strata_explore_node PRIVATE strata_ros_nodes)
strata_configure_target(strata_explore_node)

# The simulator behind the same topics a real robot of that shape uses (strata/ros/contract.hpp).
add_executable(strata_sim_node
  sim_node_main.cpp
  sim_node_config.cpp
  sim_node.cpp
  sim_messages.cpp
)
target_link_libraries(strata_sim_node PRIVATE strata::ros strata::sim strata::robot strata::data)
strata_configure_target(strata_sim_node)
install(TARGETS strata_explore_node strata_sim_node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The ROS package folder roslaunch finds (ros/package.xml): the nodes are built into it, its
# launch/ and data/ are links to the source tree. scripts/ros_explore.sh puts its parent on
# ROS_PACKAGE_PATH.
set(STRATA_ROS_PACKAGE_DIR ${PROJECT_BINARY_DIR}/ros_package/strata)
file(MAKE_DIRECTORY ${STRATA_ROS_PACKAGE_DIR})
configure_file(${PROJECT_SOURCE_DIR}/ros/package.xml ${STRATA_ROS_PACKAGE_DIR}/package.xml COPYONLY)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/ros/launch ${STRATA_ROS_PACKAGE_DIR}/launch SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data ${STRATA_ROS_PACKAGE_DIR}/data SYMBOLIC)
set_target_properties(strata_explore_node strata_sim_node PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${STRATA_ROS_PACKAGE_DIR})
