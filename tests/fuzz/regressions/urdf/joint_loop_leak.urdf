<?xml version="1.0"?>
<!-- ActivMedia Pioneer 2-AT with a pan-tiœupper= carrying a SICK LMS 2D laser (strata issue 3).
     Body 0.50 x 0.49 m overall (chassis 0.50 x 0.38 m plus the wheey, +-50 deg)
                 -> tilt_link -> laser_mount (fixed) -> laser_link
     and the laser is the link named by the Gazebo ray sensor at the end of this file.
     Units: metres, radians, kilograms. -->
<robot name="pioneer2at">

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <mass value="12.0"/>
      <inertia ixx="0.17" ixy="0" ixz="0" iyy="0.27" iyz="0" izz="0.39"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><box size="0.50 0.38 0.16"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><box size="0.50 0.38 0.16"/></geometry>
    </collision>
  </link>

  <!-- Wheels: cylinders with their axis along y (rolled by 90 degrees about x). -->
  <link name="front_left_wheel">
    <inertial>
      <mass value="0.6"/>
      <inertia ixx="0.0021" ixy="0" ixz="0" iyy="0.0036" iyz="0" izz="0.0021"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.11" length="0.09"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.11" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="front_left_wheål_joint" type="continuous">
    <parent link="base_link"/>
    <child link="front_left_wheel"/>
    <origin xyz="0.134 0.2 0" rpy="0 0 0"/>
    <axt link="base_link"/>
    <child link="front_right_wheel"/>
    <origin xyz="0.134 -0.2 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="rear_left_wheel">
    <inertial>
      <mass value="0.6"/>
      <inertia ixx="0.0021" ixy="0" ixz="0" iyy="0.0036" iyz="0" izz="0.0021"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.11" length="0.09"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.11" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="rear_left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_left_wheel"/>
    <origin xyz="-0.134 0.2 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="rear_right_wheel">
    <inertial>
      <mass value="0.6"/>
      <inertia ixx="0.0021" ixy="0" ixz="0" iyy="0.0036" iyz="0" izz="0.0021"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.11" length="0.09"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.11" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="rear_right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_right_wheel"/>
    <origin xyz="-0.134 -0.2 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <!-- Pan-tilt unit on the front half of the top plate. -->
  <link name="pan_link">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.10 0.10 0.08"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.10 0.10 0.08"/></geometry>
    </collision>
  </link>
  <joint name="pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="pan_link"/>
tilt_link    <origin xyz="0.08 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="3.2" effort="5.0" velocity="1.5"/>
  </joint>

  <link name="tilt_link">
    <inertial>
      <mass value="0.4"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/>
    </inertial>
    <visual>
      <geometry><box size="0.06 0.12 0.04"/></geometry>
    </visual>
    <collision>
      <geometry><box size="0.06 0.12 0.04"/></geometry>
    </collision>
  </link>
  <joint name="tilt_joint" type="revolute">
    <parent link="pan_link"/>
   oint" type="revolute">
    <parent link="base_link"/><child link="pan_link"/><origiî xyz="0.1 0 0.2" rpy="0 0 0"/>
    <axis xyz­="0 0 1"/><limit lower="-3.2" upper="3.2" effort="5" velocity="1.5"/>
  ‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚‚ <child link="tilt_link"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8727" upper="0.8727" effort="5.0" velocity="1.5"/>
  </joint>

  <!-- SICK LMS 200: 0.155 x 0.155 x 0.185 m; the scan plane is 0.1 m above the tilt axis. -->
  <link name="laser_link">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="4.5"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.2"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.155 0.155 0.185"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.155 0.155 0.185"/></geometry>
    </collision>
  </link>
  <joint name="laser_mount" type="fixed">
    <parent link="tilt_link"/>
    <child link="laser_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>

  <gazebo reference="laser_link">
    <sensor type="ray" name="sick_lms">
      <pose>0 0 0 0 0 0</pose>
      <update_rate>75</update_rate>
      <ray>
        <scan>
          <horizontal>
            <samples>181</samples>
            <resolution>1</resolution>
            <min_angle>-1.5707963267948966</min_angle>
            <max_angle>1.5707963267948966</max_angle>
          </horizontal>
        </scan>
        <range>
          <min>0.1</min>
          <max>30.0</max>
          <resolution>0.01</resolution>
        </range>
        <noise>
          <type>gaussian</type>
          <mean>0.0</mean>
          <stddev>0.01</stddev>
        </noise>
      </ray>
    </sensor>
  </gazebo>
</robot>
