<?xml version="1.0"?>
<!-- The foot-bot as the original studies simulated it (experiment E2): the
     ARGoS foot-bot's heights on the studies' 0.116 m footprint. Frames: the
     base_link origin is on the floor under the body's centre, x forward,
     y left, z up. Dimensions and their sources: docs/models.md. -->
<robot name="footbot_study">
  <material name="chassis"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="tyre"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="led_ring"><color rgba="0.95 0.95 0.95 1"/></material>
  <material name="mast"><color rgba="0.8 0.9 1 0.4"/></material>

  <!-- 0.84 kg in all: 0.74 kg body and mast, 0.05 kg per wheel. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.076"/>
      <mass value="0.74"/>
      <!-- solid cylinder r 0.058, h 0.142 -->
      <inertia ixx="1.866e-3" ixy="0" ixz="0" iyy="1.866e-3" iyz="0" izz="1.245e-3"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.076"/>
      <geometry><cylinder radius="0.058" length="0.142"/></geometry>
      <material name="chassis"/>
    </visual>
    <!-- The LED ring around the top of the body, seen by cameras and videos. -->
    <visual>
      <origin xyz="0 0 0.141"/>
      <geometry><cylinder radius="0.06" length="0.012"/></geometry>
      <material name="led_ring"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.218"/>
      <geometry><cylinder radius="0.01" length="0.142"/></geometry>
      <material name="mast"/>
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
    <!-- The body: 5 mm above the floor to 0.147 m. -->
    <collision>
      <origin xyz="0 0 0.076"/>
      <geometry><cylinder radius="0.058" length="0.142"/></geometry>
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
      <!-- solid cylinder r 0.029, width 0.014, axis y -->
      <inertia ixx="1.133e-5" ixy="0" ixz="0" iyy="2.103e-5" iyz="0" izz="1.133e-5"/>
    </inertial>
    <visual>
      <origin rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.029" length="0.014"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <origin rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.029" length="0.014"/></geometry>
    </collision>
  </link>

  <link name="right_wheel">
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="1.133e-5" ixy="0" ixz="0" iyy="2.103e-5" iyz="0" izz="1.133e-5"/>
    </inertial>
    <visual>
      <origin rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.029" length="0.014"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <origin rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.029" length="0.014"/></geometry>
    </collision>
  </link>

  <!-- velocity: the motor's no-load speed, 1.5 x max_speed / wheel radius
       (torque falls linearly to 0 there); max_speed caps the commands. -->
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.0475 0.029"/>
    <axis xyz="0 1 0"/>
    <limit effort="0.2" velocity="5.17"/>
  </joint>

  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.0475 0.029"/>
    <axis xyz="0 1 0"/>
    <limit effort="0.2" velocity="5.17"/>
  </joint>

  <swarmsim>
    <!-- As the foot-bot: electronics 20 W, motors at 50 % (docs/physics.md, "Energy"). -->
    <power idle="20" motor_efficiency="0.5"/>
    <sensor type="proximity_ring" count="24" range="0.15" height="0.06"/>
    <sensor type="light_ring" count="8" range="5" height="0.1"/>
    <sensor type="ground_sensors" count="4" offset="0.04"/>
    <sensor type="omnidirectional_camera" range="0.6" height="0.289"/>
    <sensor type="ground_proximity" count="8" offset="0.065" height="0.02" range="0.05"/>
    <!-- The LED ring is the ring other robots grip. -->
    <sensor type="grippable_ring" radius="0.06" height="0.141" thickness="0.012"/>
    <sensor type="gripper"/>
    <sensor type="traction"/>
    <actuator type="differential_drive" body="treels" left_joint="left_wheel_joint"
              right_joint="right_wheel_joint" max_speed="0.1"/>
    <actuator type="led_ring" count="12"/>
    <actuator type="prey_holder"/>
    <!-- The jaw closes 11 mm outside the body, at the LED ring's height: a
         gripped pair stands 0.131 m apart, centre to centre. -->
    <actuator type="gripper" reach="0.071" height="0.141" break_force="50"
              turret_speed="1" turret_torque="0.5"/>
  </swarmsim>
</robot>
