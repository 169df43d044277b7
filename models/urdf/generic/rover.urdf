<?xml version="1.0" ?>
<!-- =================================================================================== -->
<!-- |  A four-wheeled skid-steer rover, written by hand for swarmsim in the shape       | -->
<!-- |  xacro gives its output: links and joints interleaved, attributes in alphabetical | -->
<!-- |  order, materials defined inside the first visual that uses them, computed        | -->
<!-- |  values printed at full float precision, and no <limit> on the wheel joints.      | -->
<!-- =================================================================================== -->
<!-- Frames: base_footprint is on the floor under the chassis centre, x forward, y left,
     z up; base_link is 0.06 m above it, at the wheel axles (wheel radius 0.06 m).
     The chassis box runs from 0.04 m to 0.16 m above the floor. 8.0 kg in all:
     chassis 6.0, wheels 4 x 0.4, top plate 0.3, sensor rail 0.1. -->
<robot name="rover">
  <link name="base_footprint"/>
  <joint name="base_footprint_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.06"/>
    <parent link="base_footprint"/>
    <child link="base_link"/>
  </joint>
  <link name="base_link">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.04"/>
      <geometry>
        <mesh filename="meshes/rover_chassis.stl"/>
      </geometry>
      <material name="orange">
        <color rgba="1.0 0.45 0.0 1.0"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.04"/>
      <geometry>
        <box size="0.42 0.31 0.12"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.04"/>
      <mass value="6.0"/>
      <inertia ixx="0.05525" ixy="0.0" ixz="0.0" iyy="0.09539999999999998" iyz="0.0" izz="0.13624999999999998"/>
    </inertial>
  </link>
  <link name="front_left_wheel">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="meshes/rover_wheel.stl"/>
      </geometry>
      <material name="black">
        <color rgba="0.1 0.1 0.1 1.0"/>
      </material>
    </visual>
    <collision>
      <origin rpy="1.5708 0 0" xyz="0 0 0"/>
      <geometry>
        <cylinder length="0.05" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00044333333333333334" ixy="0.0" ixz="0.0" iyy="0.0007199999999999999" iyz="0.0" izz="0.00044333333333333334"/>
    </inertial>
  </link>
  <joint name="front_left_wheel_joint" type="continuous">
    <origin rpy="0 0 0" xyz="0.14 0.19 0"/>
    <parent link="base_link"/>
    <child link="front_left_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="rear_left_wheel">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="meshes/rover_wheel.stl"/>
      </geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin rpy="1.5708 0 0" xyz="0 0 0"/>
      <geometry>
        <cylinder length="0.05" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00044333333333333334" ixy="0.0" ixz="0.0" iyy="0.0007199999999999999" iyz="0.0" izz="0.00044333333333333334"/>
    </inertial>
  </link>
  <joint name="rear_left_wheel_joint" type="continuous">
    <origin rpy="0 0 0" xyz="-0.14 0.19 0"/>
    <parent link="base_link"/>
    <child link="rear_left_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="front_right_wheel">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="meshes/rover_wheel.stl"/>
      </geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin rpy="1.5708 0 0" xyz="0 0 0"/>
      <geometry>
        <cylinder length="0.05" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00044333333333333334" ixy="0.0" ixz="0.0" iyy="0.0007199999999999999" iyz="0.0" izz="0.00044333333333333334"/>
    </inertial>
  </link>
  <joint name="front_right_wheel_joint" type="continuous">
    <origin rpy="0 0 0" xyz="0.14 -0.19 0"/>
    <parent link="base_link"/>
    <child link="front_right_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="rear_right_wheel">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        <mesh filename="meshes/rover_wheel.stl"/>
      </geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin rpy="1.5708 0 0" xyz="0 0 0"/>
      <geometry>
        <cylinder length="0.05" radius="0.06"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00044333333333333334" ixy="0.0" ixz="0.0" iyy="0.0007199999999999999" iyz="0.0" izz="0.00044333333333333334"/>
    </inertial>
  </link>
  <joint name="rear_right_wheel_joint" type="continuous">
    <origin rpy="0 0 0" xyz="-0.14 -0.19 0"/>
    <parent link="base_link"/>
    <child link="rear_right_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="imu_link"/>
  <joint name="imu_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.02"/>
    <parent link="base_link"/>
    <child link="imu_link"/>
  </joint>
  <!-- The top plate's frame is on the chassis top, at the plate's bottom face. -->
  <link name="top_plate">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.005"/>
      <geometry>
        <box size="0.3 0.25 0.01"/>
      </geometry>
      <material name="dark_grey">
        <color rgba="0.25 0.25 0.27 1.0"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.005"/>
      <geometry>
        <box size="0.3 0.25 0.01"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.005"/>
      <mass value="0.3"/>
      <inertia ixx="0.0015650000000000002" ixy="0.0" ixz="0.0" iyy="0.0022524999999999997" iyz="0.0" izz="0.0038125"/>
    </inertial>
  </link>
  <joint name="top_plate_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.1"/>
    <parent link="base_link"/>
    <child link="top_plate"/>
  </joint>
  <!-- The sensor rail lies across the front of the plate, its frame on the plate's top. -->
  <link name="sensor_rail">
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.01"/>
      <geometry>
        <box size="0.02 0.25 0.02"/>
      </geometry>
      <material name="aluminium">
        <color rgba="0.8 0.8 0.82 1.0"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.01"/>
      <geometry>
        <box size="0.02 0.25 0.02"/>
      </geometry>
    </collision>
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.01"/>
      <mass value="0.1"/>
      <inertia ixx="0.0005241666666666667" ixy="0.0" ixz="0.0" iyy="6.6666666666666675e-06" iyz="0.0" izz="0.0005241666666666667"/>
    </inertial>
  </link>
  <joint name="sensor_rail_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0.12 0 0.01"/>
    <parent link="top_plate"/>
    <child link="sensor_rail"/>
  </joint>
  <swarmsim>
    <actuator type="differential_drive" body="links" left_joint="front_left_wheel_joint rear_left_wheel_joint" right_joint="front_right_wheel_joint rear_right_wheel_joint" max_speed="0.6"/>
    <sensor type="range_and_bearing" range="3"/>
    <!-- A laser scanner on the rail, 2 cm above it: its distances from there. -->
    <sensor type="distance_scanner" count="36" range="4" height="0.02" rotation_speed="62.832" link="sensor_rail"/>
    <actuator type="range_and_bearing"/>
    <actuator type="led_ring" count="4"/>
  </swarmsim>
</robot>
