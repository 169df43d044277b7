<?xml version="1.0"?>
<!-- The s-bot of experiment E1 (the foot-bot's predecessor). Frames: the
     base_link origin is on the floor under the body's centre, x forward,
     y left, z up. Dimensions and their sources: docs/models.md. -->
<robot name="sbot">
  <material name="chassis"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="tyre"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="led_ring"><color rgba="0.95 0.95 0.95 1"/></material>
  <material name="camera_tube"><color rgba="0.8 0.9 1 0.4"/></material>

  <!-- 0.66 kg in all: 0.56 kg body, 0.05 kg per wheel. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.0525"/>
      <mass value="0.56"/>
      <!-- solid cylinder r 0.058, h 0.095 -->
      <inertia ixx="8.921e-4" ixy="0" ixz="0" iyy="8.921e-4" iyz="0" izz="9.419e-4"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0525"/>
      <geometry><cylinder radius="0.058" length="0.095"/></geometry>
      <material name="chassis"/>
    </visual>
    <!-- The LED ring around the top of the body, seen by cameras and videos. -->
    <visual>
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.06" length="0.012"/></geometry>
      <material name="led_ring"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.14"/>
      <geometry><cylinder radius="0.015" length="0.08"/></geometry>
      <material name="camera_tube"/>
    </visual>
    <visual>
      <origin xyz="0.04 0 0.011"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="tyre"/>
    </visual>
    <visual>
      <origin xyz="-0.04 0 0.011"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="tyre"/>
    </visual>
    <!-- The body: 5 mm above the floor to 0.1 m. -->
    <collision>
      <origin xyz="0 0 0.0525"/>
      <geometry><cylinder radius="0.058" length="0.095"/></geometry>
    </collision>
    <!-- Casters 1 mm above the floor: touching casters take the weight off
         the wheels in the rigid-body solver (shared measured facts). -->
    <collision>
      <origin xyz="0.04 0 0.011"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.04 0 0.011"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>

  <link name="left_wheel">
    <inertial>
      <mass value="0.05"/>
      <!-- solid cylinder r 0.02, width 0.015, axis y -->
      <inertia ixx="5.937e-6" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="5.937e-6"/>
    </inertial>
    <visual>
      <origin rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.02" length="0.015"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <origin rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.02" length="0.015"/></geometry>
    </collision>
  </link>

  <link name="right_wheel">
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="5.937e-6" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="5.937e-6"/>
    </inertial>
    <visual>
      <origin rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.02" length="0.015"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <origin rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.02" length="0.015"/></geometry>
    </collision>
  </link>

  <!-- velocity: the motor's no-load speed, 1.5 x max_speed / wheel radius
       (torque falls linearly to 0 there); max_speed caps the commands. -->
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.05 0.02"/>
    <axis xyz="0 1 0"/>
    <limit effort="0.15" velocity="7.5"/>
  </joint>

  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.05 0.02"/>
    <axis xyz="0 1 0"/>
    <limit effort="0.15" velocity="7.5"/>
  </joint>

  <swarmsim>
    <!-- Electronics 6 W, motors at 50 %: about 1.5 h on a 10 Wh battery
         (docs/physics.md, "Energy"). -->
    <power idle="6" motor_efficiency="0.5"/>
    <sensor type="proximity_ring" count="16" range="0.15" height="0.045"/>
    <sensor type="light_ring" count="8" range="5" height="0.08"/>
    <sensor type="ground_sensors" count="4" offset="0.04"/>
    <sensor type="omnidirectional_camera" range="0.6" height="0.18"/>
    <actuator type="differential_drive" body="treels" left_joint="left_wheel_joint"
              right_joint="right_wheel_joint" max_speed="0.1"/>
    <actuator type="led_ring" count="8"/>
    <actuator type="prey_holder"/>
  </swarmsim>
</robot>
