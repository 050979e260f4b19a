<?xml version="1.0"?>
<robot name="mini">
  <link name="base_link">
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><box size="0.5 0.4 0.2"/></geometry></collision>
  </link>
  <link name="wheel"><collision><geometry><cylinder radius="0.1" length="0.05"/></geometry></collision></link>
  <joint name="wheel_joint" type="continuous">
    <parent link="base_link"/><child link="wheel"/><origin xyz="0 0.2 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="pan_link"><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
  <joint name="pan_joint" type="revolute">
    <parent link="base_link"/><child link="pan_link"/><origin xyz="0.1 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3.2" upper="3.2" effort="5" velocity="1.5"/>
  </joint>
  <link name="tilt_link"/>
  <joint name="tilt_joint" type="revolute">
    <parent link="pan_link"/><child link="tilt_link"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 1 0"/><limit lower="-0.8" upper="0.8" effort="5" velocity="1.5"/>
  </joint>
  <link name="laser_link"/>
  <joint name="laser_mount" type="fixed">
    <parent link="tilt_link"/><child link="laser_link"/><origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
  <gazebo reference="laser_link">
    <sensor type="ray" name="laser">
      <pose>0 0 0 0 0 0</pose>
      <update_rate>10</update_rate>
      <ray>
        <scan><horizontal><samples>91</samples><min_angle>-1.57</min_angle><max_angle>1.57</max_angle></horizontal>
        <vertical><samples>1</samples></vertical></scan>
        <range><min>0.1</min><max>30</max></range>
        <noise><type>gaussian</type><mean>0</mean><stddev>0.01</stddev></noise>
      </ray>
    </sensor>
  </gazebo>
</robot>
