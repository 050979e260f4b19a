<!-- strata_explore_node alone, for a real robot: the robot's drivers publish odom (and tf),
     joint_states and the laser's scan lines, take cmd_vel and joint_command, and put the URDF on
     robot_description (DESIGN.md section 6's shape). Map the topics onto the robot's own:

       roslaunch strata explore.launch cmd_vel:=/base/cmd_vel odom:=/base/odom scan:=/tilt_scan \
           joint_states:=/ptu/joint_states joint_command:=/ptu/cmd out:=$HOME/maps/run1

     With a robot that assembles its sweeps itself, scan_mode:=cloud and cloud:=/its/cloud.
     The node writes map.mls, map.ply, trajectory.tum and summary.json to `out` when the
     exploration ends (or on Ctrl-C), and publishes the map on /explore/map as it goes. -->
<launch>
  <arg name="cmd_vel" default="cmd_vel"/>
  <arg name="odom" default="odom"/>
  <arg name="joint_states" default="joint_states"/>
  <arg name="joint_command" default="joint_command"/>
  <arg name="scan" default="scan"/>
  <arg name="cloud" default="cloud"/>
  <arg name="scan_mode" default="lines"/>
  <arg name="speed" default="0.3"/>
  <arg name="turn_rate" default="0.6"/>
  <arg name="strategy" default="paper"/>
  <arg name="max_scans" default="200"/>
  <arg name="config" default=""/>
  <arg name="out" default="$(optenv PWD /tmp)/out/ros_explore"/>

  <node pkg="strata" type="strata_explore_node" name="explore" output="screen">
    <remap from="cmd_vel" to="$(arg cmd_vel)"/>
    <remap from="odom" to="$(arg odom)"/>
    <remap from="joint_states" to="$(arg joint_states)"/>
    <remap from="joint_command" to="$(arg joint_command)"/>
    <remap from="scan" to="$(arg scan)"/>
    <remap from="cloud" to="$(arg cloud)"/>
    <param name="scan_mode" value="$(arg scan_mode)"/>
    <param name="speed" value="$(arg speed)"/>
    <param name="turn_rate" value="$(arg turn_rate)"/>
    <param name="strategy" value="$(arg strategy)"/>
    <param name="max_scans" value="$(arg max_scans)"/>
    <param name="config" value="$(arg config)"/>
    <param name="out" value="$(arg out)"/>
  </node>
</launch>
