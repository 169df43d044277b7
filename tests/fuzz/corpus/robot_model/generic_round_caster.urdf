<?xml version="1.0"?>
<!-- A round two-wheeled robot in the shape of small research and vacuum robots:
     a disc body, two drive wheels recessed inside its outline and two swivel
     casters, front and rear. Frames: the base_link origin is on the floor under
     the body's centre, x forward, y left, z up. The body runs from 0.01 m to
     0.10 m above the floor. 2.78 kg in all: body 2.5, drive wheels 2 x 0.1,
     casters 2 x (0.02 swivel + 0.02 wheel). -->
<robot name="round_caster">
  <material name="shell"><color rgba="0.92 0.92 0.9 1"/></material>
  <material name="bumper"><color rgba="0.2 0.2 0.22 1"/></material>
  <material name="tyre"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="caster"><color rgba="0.55 0.55 0.6 1"/></material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.055"/>
      <mass value="2.5"/>
      <!-- solid cylinder r 0.17, h 0.09 -->
      <inertia ixx="0.01975" ixy="0" ixz="0" iyy="0.01975" iyz="0" izz="0.036125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.055"/>
      <geometry><cylinder radius="0.17" length="0.09"/></geometry>
      <material name="shell"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.03"/>
      <geometry><cylinder radius="0.172" length="0.03"/></geometry>
      <material name="bumper"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.055"/>
      <geometry><cylinder radius="0.17" length="0.09"/></geometry>
    </collision>
  </link>

  <link name="left_wheel">
    <inertial>
      <mass value="0.1"/>
      <!-- solid cylinder r 0.035, width 0.02, axis y -->
      <inertia ixx="3.3958e-5" ixy="0" ixz="0" iyy="6.125e-5" iyz="0" izz="3.3958e-5"/>
    </inertial>
    <visual>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.035" length="0.02"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.035" length="0.02"/></geometry>
    </collision>
  </link>

  <link name="right_wheel">
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="3.3958e-5" ixy="0" ixz="0" iyy="6.125e-5" iyz="0" izz="3.3958e-5"/>
    </inertial>
    <visual>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.035" length="0.02"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.035" length="0.02"/></geometry>
    </collision>
  </link>

  <!-- Each caster: a swivel (the fork, turning freely about z) carrying a small
       wheel that trails 15 mm behind the swivel axis, its bottom on the floor. -->
  <link name="front_caster_swivel">
    <inertial>
      <mass value="0.02"/>
      <!-- solid cylinder r 0.008, h 0.015, axis z -->
      <inertia ixx="6.95e-7" ixy="0" ixz="0" iyy="6.95e-7" iyz="0" izz="6.4e-7"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.008" length="0.015"/></geometry>
      <material name="caster"/>
    </visual>
  </link>

  <link name="front_caster_wheel">
    <inertial>
      <mass value="0.02"/>
      <!-- solid cylinder r 0.015, width 0.01, axis y -->
      <inertia ixx="1.2917e-6" ixy="0" ixz="0" iyy="2.25e-6" iyz="0" izz="1.2917e-6"/>
    </inertial>
    <visual>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.015" length="0.01"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.015" length="0.01"/></geometry>
    </collision>
  </link>

  <link name="rear_caster_swivel">
    <inertial>
      <mass value="0.02"/>
      <inertia ixx="6.95e-7" ixy="0" ixz="0" iyy="6.95e-7" iyz="0" izz="6.4e-7"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.008" length="0.015"/></geometry>
      <material name="caster"/>
    </visual>
  </link>

  <link name="rear_caster_wheel">
    <inertial>
      <mass value="0.02"/>
      <inertia ixx="1.2917e-6" ixy="0" ixz="0" iyy="2.25e-6" iyz="0" izz="1.2917e-6"/>
    </inertial>
    <visual>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.015" length="0.01"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.015" length="0.01"/></geometry>
    </collision>
  </link>

  <!-- Drive wheels: centres at their radius above the floor. -->
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.12 0.035"/>
    <axis xyz="0 1 0"/>
    <limit effort="1.0" velocity="20"/>
  </joint>

  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.12 0.035"/>
    <axis xyz="0 1 0"/>
    <limit effort="1.0" velocity="20"/>
  </joint>

  <!-- Casters: swivel axis 0.04 m above the floor; the wheel's centre
       0.04 - 0.025 = 0.015 m, its radius. -->
  <joint name="front_caster_swivel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="front_caster_swivel"/>
    <origin xyz="0.13 0 0.04"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.0005" friction="0.0"/>
  </joint>

  <joint name="front_caster_wheel_joint" type="continuous">
    <parent link="front_caster_swivel"/>
    <child link="front_caster_wheel"/>
    <origin xyz="-0.015 0 -0.025"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.0005" friction="0.0"/>
  </joint>

  <joint name="rear_caster_swivel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_caster_swivel"/>
    <origin xyz="-0.13 0 0.04"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.0005" friction="0.0"/>
  </joint>

  <joint name="rear_caster_wheel_joint" type="continuous">
    <parent link="rear_caster_swivel"/>
    <child link="rear_caster_wheel"/>
    <origin xyz="-0.015 0 -0.025"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.0005" friction="0.0"/>
  </joint>

  <swarmsim>
    <actuator type="differential_drive" body="links" left_joint="left_wheel_joint"
              right_joint="right_wheel_joint" max_speed="0.3"/>
    <sensor type="proximity_ring" count="8" range="0.1" height="0.05"/>
  </swarmsim>
</robot>
