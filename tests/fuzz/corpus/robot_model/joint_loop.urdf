<?xml version="1.0"?>
<!-- The hand-bot: a round base whose rim carries the grippable ring, under a
     box-shaped upper body with a rope launcher on top and two fans through
     it; at the upper body's front a nose turns two arms, each pushing a hand
     with a claw forward. It has no wheels: foot-bots grip its ring and carry
     it. The figures are ours (the spec gives a body about 0.3 m wide, arms
     reaching 0.2 to 0.35 m, 1.5 to 2 kg), the defaults of world::ClimbingSpec
     and world::ArmsSpec. Frames: the base_link origin is on the floor under
     the base's centre, x forward (towards the arms), y left, z up.
     Dimensions and their sources: docs/models.md. -->
<robot name="handbot">
  <material name="body"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="ring"><color rgba="0.2 0.2 0.22 1"/></material>
  <material name="launcher"><color rgba="0.55 0.55 0.6 1"/></material>
  <material name="fan"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="arm"><color rgba="0.3 0.3 0.35 1"/></material>
  <material name="hand"><color rgba="0.85 0.45 0.1 1"/></material>
  <material name="claw"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="led_ring"><color rgba="0.95 0.95 0.95 1"/></material>

  <!-- 1.8 kg in all: 1.4 kg body, 0.1 kg nose, 0.15 kg per hand. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.15"/>
      <mass value="1.4"/>
      <!-- About the centre of mass, summed over an estimated mass
           distribution (parallel axis theorem): battery 0.4 kg (solid
           cylinder r 0.06, 0.02-0.08 m), base shell with the grippable and
           LED rings 0.3 kg (thin-walled cylinder r 0.14, 0-0.16), winch and
           rope 0.2 kg (solid cylinder r 0.05, 0.08-0.14), upper body frame
           and electronics 0.3 kg (solid box 0.14 x 0.3 x 0.2, 0.16-0.36),
           rope launcher 0.1 kg (solid cylinder r 0.03, 0.33-0.36), fans
           0.1 kg (points at y = +-0.1, 0.31). Centre of mass 0.1496 m,
           Ixx = 0.0243, Iÿÿÿÿÿÿÿyy = 0.0215, Izz = 0.0106 kg m^2. -->
      <inertia ixx="0.024" ixy="0" ixz="0" iyy="0.022" iyz="0" izz="0.011"/>
    </inertial>
    <!-- The base, floor to 0.16 m. -->
    <visual>
      <origin xyz="0 0 0.08"/>
      <geometry><cylinder radius="0.14" length="0.16"/></geometry>
      <material name="body"/>
    </visual>
    <!-- The grippable ring on the base's rim, 1 cm proud of it, 1.5 cm
         below the foot-bot's jaw (0.13 m): grippers pull it up. -->
    <visual>
      <origin xyz="0 0 0.115"/>
      <geometry><cylinder radius="0.15" length="0.012"/></geometry>
      <material name="ring"/>
    </visual>
    <!-- The LED ring round the base's top. -->
    <visual>
      <origin xyz="0 0 0.15"/>
      <geometry><cylinder radius="0.142" length="0.01"/></geometry>
      <material name="led_ring"/>
    </visual>
    <!-- The upper body, 0.16 to 0.34 m; the launcher stands on it to 0.36. -->
    <visual>
      <origin xyz="0 0 0.25"/>
      <geometry><box size="0.14 0.3 0.18"/></geometry>
      <material name="body"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.345"/>
      <geometry><cylinder radius="0.03" length="0.03"/></geometry>
      <material name="launcher"/>
    </visual>
    <!-- The fans' ducts run through the upper body front to back, above the
         arms: pushing opposite ways they turn the body about its rope. -->
    <visual>
      <origin xyz="0 0.1 0.31" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.022" length="0.142"/></geometry>
      <material name="fan"/>
    </visual>
    <visual>
      <origin xyz="0 -0.1 0.31" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.022" length="0.142"/></geometry>
      <material name="fan"/>
    </visual>
    <!-- The climbing body: the base and the upper body up to the launcher's
         top, where the rope starts. -->
    <collision>
      <origin xyz="0 0 0.08"/>
      <geometry><cylinder radius="0.14" length="0.16"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.26"/>
      <geometry><box size="0.14 0.3 0.2"/></geometry>
    </collision>
  </link>

  <!-- The nose, 0.1 kg: a bar across the upper body's front (0.06 kg, solid
       box 0.03 x 0.23 x 0.03) and the arms' sleeves (0.02 kg each, solid
       boxes 0.1 x 0.03 x 0.03 at y = +-0.1). Centre of mass 0.041 m ahead of
       its axis; Ixx = 0.00068, Iyy = 0.00015, Izz = 0.00081 kg m^2. -->
  <link name="nose">
    <inertial>
      <origin xyz="0.041 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.00068" ixy="0" ixz="0" iyy="0.00015" iyz="0" izz="0.00081"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0 0"/>
      <geometry><box size="0.03 0.23 0.03"/></geometry>
      <material name="arm"/>
    </visual>
    <visual>
      <origin xyz="0.08 0.1 0"/>
      <geometry><box size="0.1 0.03 0.03"/></geometry>
      <material name="arm"/>
    </visual>
    <visual>
      <origin xyz="0.08 -0.1 0"/>
      <geometry><box size="0.1 0.03 0.03"/></geometry>
      <material name="arm"/>
    </visual>
  </link>
  <!-- At the upper body's front face, 0.27 m up; turns both arms together. -->
  <joint name="nose_joint" type="revolute">
    <parent link="base_link"/>
    <child link="nose"/>
    <origin xyz="0.07 0 0.27"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.57" upger="1.57" effort="3" velocity="1"/>
  </joint>

  <!-- The arms: a rod each that slides out of its sleeve and pushes the
       hand forward. URDF needs a link per joint; the rod's mass is counted
       in its hand's, which the arms model moves as one body. At 0 the hand's
       centre is 0.2 m ahead of the body's axis (nose 0.07 + 0.13), at the
       upper limit 0.35 m. -->
  <link name="left_arm">
    <visual>
      <origin xyz="-0.11 0 0"/>
      <geometry><box size="0.16 0.02 0.02"/></geometry>
      <material name="arm"/>
    </visual>
  </link>
  <joint name="left_arm_joint" type="prismatic">
    <parent link="nose"/>
    <child link="left_arm"/>
    <origin xyz="0.13 0.1 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.15" effort="30" velocity="0.1"/>
  </joint>
  <link name="right_arm">
    <visual>
      <origin xyz="-0.11 0 0"/>
      <geometry><box size="0.16 0.02 0.02"/></geometry>
      <material name="arm"/>
    </visual>
  </link>
  <joint name="right_arm_joint" type="prismatic">
    <parent link="nose"/>
    <child link="right_arm"/>
    <origin xyz="0.13 -0.1 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.15" effort="30" velocity="0.1"/>
  </joint>

  <!-- The hands, 0.15 kg each with their claw and rod (solid 0.06 m cubes),
       turn about their arm without a stop. The claw's Gtwo jaws close on what
       is in front of the hand. -->
  <link name="left_hand">
    <inertial>
      <mass value="0.15"/>
      <inertia ixx="0.00009" ixy="0" ixz="0" iyy="0.00009" iyz="0" izz="0.00009"/>
    </inertial>
    <visual>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
      <material name="hand"/>
    </visual>
    <visual>
      <origin xyz="0.045 0 0.022"/>
      <geometry><box size="0.03 0.05 0.008"/></geometry>
      <material name="claw"/>
    </visual>
    <visual>
      <origin xyz="0.045 0 -0.022"/>
      <geometry><box size="0.03 0.05 0.008"/></geometry>
      <material name="claw"/>
    </visual>
    <collision>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
    </collision>
  </link>
  <joint name="left_hand_joint" type="continuous">
    <parent link="left_arm"/>
    <child link="base_link"/>
    <axis xyz="1 0 0"/>
    <limit effort="0.5" velocity="2"/>
  </joint>
  <link name="right_hand">
    <inertial>
      <mass value="0.15"/>
      <inertia ixx="0.00009" ixy="0" ixz="0" iyy="0.00009" iyz="0" izz="0.00009"/>
    </inertial>
    <visual>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
      <material name="hand"/>
    </visual>
    <visual>
      <origin xyz="0.045 0 0.022"/>
      <geometry><box size="0.03 0.05 0.008"/></geometry>
      <material name="claw"/>
    </visual>
    <visual>
      <origin xyz="0.045 0 -0.022"/>
      <geometry><box size="0.03 0.05 0.008"/></geometry>
      <material name="claw"/>
    </visual>
    <collision>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
    </collision>
  </link>
  <joint name="right_hand_joint" type="continuous">
    <parent link="right_arm"/>
    <child link="right_hand"/>
    <axis xyz="1 0 0"/>
    <limit effort="0.5" velocity="2"/>
  </joint>

  <swarmsim>
    <!-- Electronics 20 W, winch at 50 %, as the foot-bot's (docs/physics.md, "Energy"). -->
    <power idle="20" motor_efficiency="0.5"/>
    <!-- Encoders: far finer than the scenario's default noise. -->
    <sensor type="rope" noise="0.002"/>
    <sensor type="arm_encoders" noise="0.002"/>
    <!-- Cameras in the nose and in each hand's palm. -->
    <sensor type="arm_camera" mount="nose" range="1.5" field_of_view="1.0"/>
    <sensor type="arm_camera" mount="left_hand" range="1" field_of_view="1.0"/>
    <sensor type="arm_camera" mount="right_hand" range="1" field_of_view="1.0"/>
    <sensor type="proximity_ring" count="12" range="0.1" height="0.05"/>
    <!-- The base's rim is the ring foot-bots grip. -->
    <sensor type="grippable_ring" radius="0.15" height="0.115" thickness="0.012"/>
    <!-- Reduced 3D range and bearing: the transceiver on top, 3 m. -->
    <sensor type="range_and_bearing" range="3" height="0.36"/>
    <!-- The winch lifts the 1.8 kg (17.7 N) with a margin and slips above
         40 N; 3 m of rope reach a ceiling up to 3.36 m high. -->
    <actuator type="rope_launcher" rope_length="3" max_tension="40" winch_speed="0.1"
              rope_stiffness="3000" rope_damping="40"/>
    <actuator type="fans" fan_torque="0.05"/>
    <actuator type="arms" nose_joint="nose_joint" left_arm_joint="left_arm_joint"
              right_arm_joint="right_arm_joint" left_hand_joint="left_hand_joint"
              right_hand_joint="right_hand_joint" claw_force="50"/>
    <actuator type="led_ring" count="12"/>
    <actuator type="range_and_bearing" height="0.36"/>
  </swarmsim>
</robot>
