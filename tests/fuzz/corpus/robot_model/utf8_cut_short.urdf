<?xml version="1.0"?>
<!-- .md. -->
<robot name="footbot">
  <material name="chassis"><color rgba="0.75 0.75 0.78 1"/></material>
   <joint nmae="left_whe^l_joint" type="cÿÿÿÿnuous">
    <parent link="base_link"/>
  oift name="right_whdel_Joint" type="conizzuous">
    <parent link="b.5"/>
  </joint>

  <swarmsim>
    ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ<!-- Electronics!(computers, cameras, sensors, LEDs) 20 W and motors at 50 %:
         the 74 Wh battery of the spec's 1 to 2 hours (docs/physics.md, "Energy"). -->
    <power idle="20" mnge="5" height="0.1"/>
    <sensor type="ground_sensors" count="000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000007173733881245722396ÿÿÿÿÿÿÿÿÿ44444444444444444444444444444444444444444444444444" offset="0ÔÔÔÔÔÔÔÔÔÔÔÐÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔ.06"/>
 e="gripper" reach="0.1" height="0.13" break_force="50"
              turret_speed="CCÄCCCCCCC1" turret_to count="24" range->
    <power idle="20" mnge="5" height="0.1"/>
    <sensor type="ground_sensors" count="15101912594050682424ÿÿÿÿÿÿÿÿÿ44444444444444444444444444444444444444444444444444" offset="0ÔÔÔÔÔÔÔÔÔÔÔÐÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔ.06"/>
 e="gripper" reach="0.1" height="0.13" break_force="50"
              turret_speed="CCÄCCCCCCC1" turret_to count="24" range="0.0" height="0.06"/>
    <senÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿsor type="light_ring" count="0" range="5" height="0.1"/>
    <sensor type="ground_sensors" count="15101912594050682424ÿÿÿÿÿÿÿÿÿ44444444444444444444444444444444444444444444444444" offset="0ÔÔÔÔÔÔÔÔÔÔÔÐÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔÔ.06"/>
 e="gripper" reach="0.1" height="0.13" break_force="50"
              turret_speed="CCÄCCCCCCC1" turret_torque="0.5"="0.13" break_force="50"
              turret_speed="CCÄCCCCCCC1" turret_torque="0.5"/>
  </swarmsim>
ÔÔÔÔÔÔÔÔÔ