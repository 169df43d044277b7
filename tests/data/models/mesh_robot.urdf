<?xml version="1.0"?>
<!-- One mesh file named three ways: relative, package:// and scaled. -->
<robot name="mesh_robot">
  <link name="base_link">
    <visual>
      <geometry><mesh filename="meshes/tetra.stl"/></geometry>
    </visual>
    <visual>
      <geometry><mesh filename="package://models/meshes/tetra.stl"/></geometry>
    </visual>
    <collision>
      <geometry><mesh filename="meshes/tetra.stl" scale="2 2 2"/></geometry>
    </collision>
  </link>
</robot>
