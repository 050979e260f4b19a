#pragma once
// Fixtures of the robot and simulator tests: where the shipped robot and worlds are, and a
// second robot description of a different shape written here.

#include <string>

namespace strata::test {

inline std::string pioneer_urdf() {
  return std::string(STRATA_SOURCE_DIR) + "/data/robots/pioneer2at.urdf";
}
inline std::string world_file(const std::string& name) {
  return std::string(STRATA_SOURCE_DIR) + "/data/worlds/" + name;
}

/// A different robot: a base_footprint root, other names and heights, a continuous pan joint on
/// a mast, a tilt axis along -y, and a 270-degree laser with a sensor pose offset.
inline std::string mast_robot_urdf(const std::string& sensor_block_override = "",
                                   bool with_sensor = true) {
  const std::string sensor = R"(
  <gazebo reference="scanner">
    <sensor type="ray" name="hokuyo">
      <pose>0.05 0 0.02 0 0 0</pose>
      <update_rate>40</update_rate>
      <ray>
        <scan><horizontal><samples>271</samples><resolution>1</resolution>
          <min_angle>-2.35619449</min_angle><max_angle>2.35619449</max_angle></horizontal></scan>
        <range><min>0.05</min><max>20.0</max></range>
        <noise><type>gaussian</type><mean>0</mean><stddev>0.02</stddev></noise>
      </ray>
    </sensor>
  </gazebo>)";
  return std::string(R"(<?xml version="1.0"?>
<robot name="mast_bot">
  <link name="base_footprint"/>
  <link name="chassis">
    <collision><origin xyz="0 0 0.1"/><geometry><box size="0.8 0.6 0.2"/></geometry></collision>
  </link>
  <joint name="footprint_to_chassis" type="fixed">
    <parent link="base_footprint"/><child link="chassis"/><origin xyz="0 0 0.15"/>
  </joint>
  <link name="mast"><collision><origin xyz="0 0 0.5"/><geometry><cylinder radius="0.03" length="1.0"/></geometry></collision></link>
  <joint name="mast_mount" type="fixed"><parent link="chassis"/><child link="mast"/><origin xyz="-0.2 0 0.2"/></joint>
  <link name="yaw_head"/>
  <joint name="head_yaw" type="continuous"><parent link="mast"/><child link="yaw_head"/><origin xyz="0 0 1.0"/><axis xyz="0 0 1"/></joint>
  <link name="nod_head"/>
  <joint name="head_nod" type="revolute"><parent link="yaw_head"/><child link="nod_head"/><origin xyz="0.1 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-1.0" upper="1.0" effort="1" velocity="1"/></joint>
  <link name="scanner"><collision><geometry><sphere radius="0.04"/></geometry></collision></link>
  <joint name="scanner_mount" type="fixed"><parent link="nod_head"/><child link="scanner"/><origin xyz="0 0 0.05"/></joint>
)") + (with_sensor ? (sensor_block_override.empty() ? sensor : sensor_block_override) : "") +
         "\n</robot>\n";
}

}  // namespace strata::test
