<?xml version="1.0"?>
<!-- strata as a ROS 1 package, so that roslaunch finds its nodes and launch files. The build
     assembles the package folder in build/ros_package/strata (apps/ros_nodes/CMakeLists.txt):
     this file, the nodes, and links to launch/ and data/. scripts/ros_explore.sh puts it on
     ROS_PACKAGE_PATH. -->
<package format="2">
  <name>strata</name>
  <version>0.1.0</version>
  <description>Autonomous 3D exploration and multi-level surface mapping for ground robots.</description>
  <maintainer email="strata@example.org">strata developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>tf2_ros</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_srvs</depend>
</package>
