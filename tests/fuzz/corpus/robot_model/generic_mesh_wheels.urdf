<?xml version="1.0"?>
<!-- A two-wheeled robot whose wheels collide as meshes, with a ball caster at
     the back. Frames: the base_link origin is midway between the wheel centres,
     at axle height, 0.04 m (the wheel radius) above the floor; x forward, y
     left, z up. The chassis box sits 20 mm behind the axle, so the centre of
     mass is between the wheels and the caster, and runs from 0.02 m to 0.08 m
     above the floor. 0.92 kg in all: chassis 0.8, wheels 2 x 0.05, caster 0.02.
     meshes/wheel_r40.stl is a 32-sided prism, r 0.04 m, width 0.02 m, its axis
     along the mesh's y, centred: the wheels need no rpy. -->
<robot name="mesh_wheels">
  <material name="body"><color rgba="0.2 0.6 0.3 1"/></material>
  <material name="tyre"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="steel"><color rgba="0.75 0.75 0.78 1"/></material>

  <link name="base_link">
    <inertial>
      <origin xyz="-0.02 0 0.01"/>
      <mass value="0.8"/>
      <!-- solid box 0.2 x 0.16 x 0.06 -->
      <inertia ixx="1.9467e-3" ixy="0" ixz="0" iyy="2.9067e-3" iyz="0" izz="4.3733e-3"/>
    </inertial>
    <visual>
      <origin xyz="-0.02 0 0.01"/>
      <geometry><box size="0.2 0.16 0.06"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="-0.02 0 0.01"/>
      <geometry><box size="0.2 0.16 0.06"/></geometry>
    </collision>
  </link>

  <link name="left_wheel">
    <inertial>
      <mass value="0.05"/>
      <!-- solid cylinder r 0.04, width 0.02, axis y -->
      <inertia ixx="2.1667e-5" ixy="0" ixz="0" iyy="4e-5" iyz="0" izz="2.1667e-5"/>
    </inertial>
    <visual>
      <geometry><mesh filename="generic/meshes/wheel_r40.stl"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <geometry><mesh filename="generic/meshes/wheel_r40.stl"/></geometry>
    </collision>
  </link>

  <link name="right_wheel">
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="2.1667e-5" ixy="0" ixz="0" iyy="4e-5" iyz="0" izz="2.1667e-5"/>
    </inertial>
    <visual>
      <geometry><mesh filename="generic/meshes/wheel_r40.stl"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <geometry><mesh filename="generic/meshes/wheel_r40.stl"/></geometry>
    </collision>
  </link>

  <!-- The ball caster: its centre 0.02 m (its radius) above the floor.
       <contact> is PyBullet's per-link extension: a frictionless ball. -->
  <link name="caster">
    <contact>
      <lateral_friction value="0.0"/>
    </contact>
    <inertial>
      <mass value="0.02"/>
      <!-- solid sphere r 0.02 -->
      <inertia ixx="3.2e-6" ixy="0" ixz="0" iyy="3.2e-6" iyz="0" izz="3.2e-6"/>
    </inertial>
    <visual>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>

  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.1 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="0.5" velocity="15"/>
  </joint>

  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.1 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="0.5" velocity="15"/>
  </joint>

  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster"/>
    <origin xyz="-0.08 0 -0.02"/>
  </joint>

  <swarmsim>
    <actuator type="differential_drive" body="links" left_joint="left_wheel_joint"
              right_joint="right_wheel_joint" max_speed="0.4"/>
  </swarmsim>
</robot>
