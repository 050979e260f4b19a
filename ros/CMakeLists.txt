# strata::ros (issue 12): a robot::Robot over ROS 1 topics and tf, messages of strata's maps, and
# ROS bags as a scan source. Built only when ROS 1 is installed (cmake/StrataRos.cmake).
strata_add_module(ros
  SOURCES
    src/conversions.cpp
    src/scan_messages.cpp
    src/ros_robot.cpp
    src/ros_robot_scan.cpp
    src/map_messages.cpp
    src/cloud_points.cpp
    src/line_sweeps.cpp
    src/bag_poses.cpp
    src/bag_clouds.cpp
    src/bag_lines.cpp
    src/bag_source.cpp
  PUBLIC_DEPS strata::exploration strata::mapping strata::robot strata::data Eigen3::Eigen
    strata_ros_deps
)
