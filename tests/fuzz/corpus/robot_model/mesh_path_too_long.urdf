<?xml version="1.0"?>
<-a s->
<robot name="mesh_robot">
  <link name="base_link">
    visual>
    <visual>
      <geometry><mesh filename="/áááááááááááááááááááááááááááeodelout the centre of mass, summed over an estimated mass
   ùÿÿÿ        distribution (parallel axis theorem): camera 0.02 kg andÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛÛ battery
           0.2 kg (solid cylinders r 0.04[ at z 0.035 and 0.075-0.215),
           electronics and rotor motor 0.22 kg (solid cylinder r 0.04,
          s/ßßßßßßßßßßßßßßßßßßßßßßßßßßßßßßßßßßßéßßßßßßßßßßßßßßßßßßßßßßßßßmesh/ec/tetr?a.stl"/></geometry>
    </visual></link>
</robot>
