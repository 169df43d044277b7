<?xml version="1.0"?>
<!-- The full-size foot-bot, ARGoS geometry. Frames: the base_link origin is
     on the floor under the body's centre, x forward, y left, z up.
     Dimensions and their sources: docs/models.md. -->
<robot name="footbot">
  <material name="chassis"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="tyre"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="led_ring"><color rgba="0.95 0.95 0.95 1"/></material>
  <material name="mast"><color rgba="0.8 0.9 1 0.4"/></material>
  <material name="mirror"><color rgba="0.6 0.6 0.65 1"/></material>

  <!-- 1.8 kg in all: 1.5 kg body, 0.1 kg per wheel, 0.1 kg mast and camera. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.076"/>
      <mass value="1.5"/>
      <!-- solid cylinder r 0.085, h 0.142 -->
      <inertia ixx="5.23e-3" ixy="0" ixz="0" iyy="5.23e-3" iyz="0" izz="5.419e-3"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.076"/>
      <geometry><cylinder radius="0.085" length="0.142"/></geometry>
      <material name="chassis"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.13"/>
      <geometry><cylinder radius="0.086" length="0.01"/></geometry>
      <material name="led_ring"/>
    </visual>
    <visual>
      <origin xyz="0.06 0 0.011"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="tyre"/>
    </visual>
    <visual>
      <origin xyz="-0.06 0 0.011"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="tyre"/>
    </visual>
    <!-- The body: 5 mm above the floor to 0.147 m. -->
    <collision>
      <origin xyz="0 0 0.076"/>
      <geometry><cylinder radius="0.085" length="0.142"/></geometry>
    </collision>
    <!-- Casters 1 mm above the floor: touching casters take the weight off
         the wheels in the rigid-body solver (shared measured facts). -->
    <collision>
      <origin xyz="0.06 0 0.011"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.06 0 0.011"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>

  <!-- The camera mast on top of the body, its frame at the body's top; the
       mirror's centre is 0.289 m above the floor. -->
  <link name="mast">
    <inertial>
      <origin xyz="0 0 0.071"/>
      <mass value="0.1"/>
      <!-- solid cylinder r 0.01, h 0.142 -->
      <inertia ixx="1.705e-4" ixy="0" ixz="0" iyy="1.705e-4" iyz="0" izz="5e-6"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.066"/>
      <geometry><cylinder radius="0.01" length="0.132"/></geometry>
      <material name="mast"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.132"/>
      <geometry><mesh filename="../meshes/omnidirectional_mirror.stl"/></geometry>
      <material name="mirror"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.071"/>
      <geometry><cylinder radius="0.01" length="0.142"/></geometry>
    </collision>
  </link>

  <link name="left_wheel">
    <inertial>
      <mass value="0.1"/>
      <!-- solid cylinder r 0.029, width 0.02, axis y -->
      <inertia ixx="2.436e-5" ixy="0" ixz="0" iyy="4.205e-5" iyz="0" izz="2.436e-5"/>
    </inertial>
    <visual>
      <origin rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.029" length="0.02"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <origin rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.029" length="0.02"/></geometry>
    </collision>
  </link>

  <link name="right_wheel">
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="2.436e-5" ixy="0" ixz="0" iyy="4.205e-5" iyz="0" izz="2.436e-5"/>
    </inertial>
    <visual>
      <origin rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.029" length="0.02"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <origin rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.029" length="0.02"/></geometry>
    </collision>
  </link>

  <joint name="mast_joint" type="fixed">
    <parent link="base_link"/>
    <child link="mast"/>
    <origin xyz="0 0 0.147"/>
  </joint>

  <!-- velocity: the motor's no-load speed, 1.5 x max_speed / wheel radius
       (torque falls linearly to 0 there); max_speed caps the commands. -->
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.07 0.029"/>
    <axis xyz="0 1 0"/>
    <limit effort="0.4" velocity="15.5"/>
  </joint>

  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.07 0.029"/>
    <axis xyz="0 1 0"/>
    <limit effort="0.4" velocity="15.5"/>
  </joint>

  <swarmsim>
    <!-- Electronics (computers, cameras, sensors, LEDs) 20 W and motors at 50 %:
         the 37 Wh battery of the spec's 1 to 2 hours (docs/physics.md, "Energy"). -->
    <power idle="20" motor_efficiency="0.5"/>
    <sensor type="proximity_ring" count="24" range="0.1" height="0.06"/>
    <sensor type="light_ring" count="8" range="5" height="0.1"/>
    <sensor type="ground_sensors" count="4" offset="0.06"/>
    <sensor type="omnidirectional_camera" range="1.0" height="0.289"/>
    <sensor type="range_and_bearing" range="3"/>
    <sensor type="ground_proximity" count="8" offset="0.095" height="0.02" range="0.05"/>
    <sensor type="grippable_ring" radius="0.086" height="0.13" thickness="0.01"/>
    <sensor type="gripper"/>
    <sensor type="traction"/>
    <actuator type="differential_drive" body="treels" left_joint="left_wheel_joint"
              right_joint="right_wheel_joint" max_speed="0.3"/>
    <actuator type="led_ring" count="12"/>
    <actuator type="range_and_bearing"/>
    <actuator type="prey_holder"/>
    <actuator type="gripper" reach="0.1" height="0.13" break_force="50"
              turret_speed="1" turret_torque="0.5"/>
  </swarmsim>
</robot>
