<?xml version="1.0"?>
<!-- A small five-joint arm on a fixed base. The root link "world" is the Gazebo
     convention for a model fixed to the world: it has no inertial, and the
     fixed joint world_to_base bolts base_link to it.
     Frames: world and base_link are on the floor (or table top) under the
     base's centre, x forward, y left, z up. The shoulder_yaw axis is 0.05 m up
     (the base's top), the shoulder_pitch axis 0.115 m up.
     The zero pose is the arm straight out horizontally along +x: every arm
     link reaches along its own +x, and each joint sits at the far end of its
     parent link (upper_arm 0.2 m, forearm 0.18, wrist 0.06, hand 0.05; reach
     from the shoulder axis to the tool 0.49 m). Pitch joints turn about +y, so
     a positive angle lowers the links beyond them; wrist_roll turns about the
     arm's own axis, x.

     Static torque, arm straight out horizontally (the zero pose), g = 9.81,
     link masses at their centres plus a 0.5 kg payload at the tool:
       shoulder_pitch (tool 0.49 m out):
         upper_arm 0.4 kg x 0.100 m = 0.0400 kg m
         forearm   0.3 kg x 0.290 m = 0.0870
         wrist     0.1 kg x 0.410 m = 0.0410
         hand      0.1 kg x 0.465 m = 0.0465
         payload   0.5 kg x 0.490 m = 0.2450
                                      0.4595 kg m x 9.81 = 4.51 N m < 12 (2.7x)
       elbow (0.29 m to the tool):
         forearm   0.3 kg x 0.090 m = 0.0270 kg m
         wrist     0.1 kg x 0.210 m = 0.0210
         hand      0.1 kg x 0.265 m = 0.0265
         payload   0.5 kg x 0.290 m = 0.1450
                                      0.2195 kg m x 9.81 = 2.15 N m < 8 (3.7x)
       wrist_pitch (0.11 m to the tool):
         wrist     0.1 kg x 0.030 m = 0.0030 kg m
         hand      0.1 kg x 0.085 m = 0.0085
         payload   0.5 kg x 0.110 m = 0.0550
                                      0.0665 kg m x 9.81 = 0.65 N m < 3 (4.6x)
       shoulder_yaw (vertical axis) and wrist_roll (along the arm, the payload
       on its axis) hold no gravity torque in this pose. -->
<robot name="arm5">
  <material name="base_grey"><color rgba="0.3 0.3 0.32 1"/></material>
  <material name="arm_blue"><color rgba="0.15 0.35 0.75 1"/></material>
  <material name="joint_grey"><color rgba="0.7 0.7 0.72 1"/></material>
  <material name="hand_orange"><color rgba="0.95 0.5 0.1 1"/></material>

  <link name="world"/>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.025"/>
      <mass value="1.0"/>
      <!-- solid cylinder r 0.06, h 0.05, axis z -->
      <inertia ixx="1.1083e-3" ixy="0" ixz="0" iyy="1.1083e-3" iyz="0" izz="1.8e-3"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
    </collision>
  </link>

  <link name="turntable">
    <inertial>
      <origin xyz="0 0 0.02"/>
      <mass value="0.3"/>
      <!-- solid cylinder r 0.05, h 0.04, axis z -->
      <inertia ixx="2.275e-4" ixy="0" ixz="0" iyy="2.275e-4" iyz="0" izz="3.75e-4"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02"/>
      <geometry><cylinder radius="0.05" length="0.04"/></geometry>
      <material name="joint_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.02"/>
      <geometry><cylinder radius="0.05" length="0.04"/></geometry>
    </collision>
  </link>

  <link name="upper_arm">
    <inertial>
      <origin xyz="0.1 0 0"/>
      <mass value="0.4"/>
      <!-- solid box 0.2 x 0.04 x 0.04 -->
      <inertia ixx="1.0667e-4" ixy="0" ixz="0" iyy="1.3867e-3" iyz="0" izz="1.3867e-3"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 0"/>
      <geometry><box size="0.2 0.04 0.04"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0.1 0 0"/>
      <geometry><box size="0.2 0.04 0.04"/></geometry>
    </collision>
  </link>

  <link name="forearm">
    <inertial>
      <origin xyz="0.09 0 0"/>
      <mass value="0.3"/>
      <!-- solid box 0.18 x 0.035 x 0.035 -->
      <inertia ixx="6.125e-5" ixy="0" ixz="0" iyy="8.4063e-4" iyz="0" izz="8.4063e-4"/>
    </inertial>
    <visual>
      <origin xyz="0.09 0 0"/>
      <geometry><box size="0.18 0.035 0.035"/></geometry>
      <material name="arm_blue"/>
    </visual>
    <collision>
      <origin xyz="0.09 0 0"/>
      <geometry><box size="0.18 0.035 0.035"/></geometry>
    </collision>
  </link>

  <!-- A cylinder along x: URDF cylinders lie along z, turned by pitch pi/2. -->
  <link name="wrist">
    <inertial>
      <origin xyz="0.03 0 0"/>
      <mass value="0.1"/>
      <!-- solid cylinder r 0.018, h 0.06, axis x -->
      <inertia ixx="1.62e-5" ixy="0" ixz="0" iyy="3.81e-5" iyz="0" izz="3.81e-5"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.018" length="0.06"/></geometry>
      <material name="joint_grey"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.018" length="0.06"/></geometry>
    </collision>
  </link>

  <link name="hand">
    <inertial>
      <origin xyz="0.025 0 0"/>
      <mass value="0.1"/>
      <!-- solid box 0.05 x 0.04 x 0.02 -->
      <inertia ixx="1.6667e-5" ixy="0" ixz="0" iyy="2.4167e-5" iyz="0" izz="3.4167e-5"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0"/>
      <geometry><box size="0.05 0.04 0.02"/></geometry>
      <material name="hand_orange"/>
    </visual>
    <collision>
      <origin xyz="0.025 0 0"/>
      <geometry><box size="0.05 0.04 0.02"/></geometry>
    </collision>
  </link>

  <!-- The tool frame at the hand's tip, where a payload is attached. -->
  <link name="tool">
    <inertial>
      <mass value="0.001"/>
      <inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/>
    </inertial>
  </link>

  <joint name="world_to_base" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0"/>
  </joint>

  <joint name="shoulder_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="turntable"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="5" velocity="2.0"/>
    <dynamics damping="0.05" friction="0.02"/>
  </joint>

  <joint name="shoulder_pitch" type="revolute">
    <parent link="turntable"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.065"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="1.8" effort="12" velocity="2.0"/>
    <dynamics damping="0.05" friction="0.02"/>
  </joint>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="1.8" effort="8" velocity="2.0"/>
    <dynamics damping="0.05" friction="0.02"/>
  </joint>

  <joint name="wrist_pitch" type="revolute">
    <parent link="forearm"/>
    <child link="wrist"/>
    <origin xyz="0.18 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="1.8" effort="3" velocity="2.0"/>
    <dynamics damping="0.05" friction="0.02"/>
  </joint>

  <joint name="wrist_roll" type="revolute">
    <parent link="wrist"/>
    <child link="hand"/>
    <origin xyz="0.06 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.6" upper="2.6" effort="1.5" velocity="2.0"/>
    <dynamics damping="0.05" friction="0.02"/>
  </joint>

  <joint name="hand_to_tool" type="fixed">
    <parent link="hand"/>
    <child link="tool"/>
    <origin xyz="0.05 0 0"/>
  </joint>

  <swarmsim>
    <actuator type="joint_motor" joints="shoulder_yaw shoulder_pitch elbow wrist_pitch wrist_roll"/>
    <sensor type="joint_state" joints="shoulder_yaw shoulder_pitch elbow wrist_pitch wrist_roll" noise="0.001"/>
  </swarmsim>
</robot>
