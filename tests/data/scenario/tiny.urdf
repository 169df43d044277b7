<?xml version="1.0"?>
<!-- A stand-in robot model: the scenario loader only checks that it exists. -->
<robot name="tiny">
  <link name="base"/>
</robot>
