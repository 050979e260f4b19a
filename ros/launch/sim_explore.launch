<!-- The whole system over ROS with no hardware: strata_sim_node is the robot (the Pioneer with its
     tilting laser in a simulated world, on the topics a real one uses: cmd_vel, odom, tf,
     joint_states, joint_command, scan), strata_explore_node explores it until no candidate
     viewpoint is left and writes map.mls, map.ply, trajectory.tum and summary.json to `out`.
     Both run on the simulator's clock (/use_sim_time), `real_time_factor` times faster than
     real time. The launch ends when the exploration does.

       scripts/ros_explore.sh                           # indoor.sdf, out/ros_explore
       scripts/ros_explore.sh world:=/path/world.sdf start_x:=1 real_time_factor:=5

     For a real robot, leave the simulator out: see the README, "Exploring over ROS". -->
<launch>
  <arg name="world" default="$(find strata)/data/worlds/indoor.sdf"/>
  <arg name="robot" default="$(find strata)/data/robots/pioneer2at.urdf"/>
  <arg name="start_x" default="0"/>
  <arg name="start_y" default="0"/>
  <arg name="start_yaw" default="0"/>
  <arg name="seed" default="1"/>
  <arg name="noise" default="true"/>
  <arg name="real_time_factor" default="10"/>
  <arg name="strategy" default="paper"/>
  <arg name="max_scans" default="200"/>
  <arg name="out" default="$(optenv PWD /tmp)/out/ros_explore"/>
  <arg name="config" default=""/>

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(arg robot)"/>

  <node pkg="strata" type="strata_sim_node" name="sim" output="screen" required="true">
    <param name="world" value="$(arg world)"/>
    <param name="start_x" value="$(arg start_x)"/>
    <param name="start_y" value="$(arg start_y)"/>
    <param name="start_yaw" value="$(arg start_yaw)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="noise" value="$(arg noise)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
  </node>

  <node pkg="strata" type="strata_explore_node" name="explore" output="screen" required="true">
    <param name="strategy" value="$(arg strategy)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="max_scans" value="$(arg max_scans)"/>
    <param name="out" value="$(arg out)"/>
    <param name="force" value="true"/>
    <param name="config" value="$(arg config)"/>
    <!-- The simulator reports falls and collisions; a real robot's bumper or cliff sensor could. -->
    <param name="events_topic" value="/sim/events"/>
  </node>
</launch>
