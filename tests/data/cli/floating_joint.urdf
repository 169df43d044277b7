<robot name="floating">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="loose"><inertial><mass value="0.1"/><inertia ixx="1e-4" iyy="1e-4" izz="1e-4" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <!-- A floating joint: swarmsim refuses it rather than simulate it as something else. -->
  <joint name="free" type="floating"><parent link="base"/><child link="loose"/></joint>
</robot>
