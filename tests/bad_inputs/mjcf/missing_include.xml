<?xml version="1.0"?>
<!-- an include of a file that does not exist -->
<mujoco model="box">
  <include file="no_such_robot.xml"/>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="box" pos="0 0 0.2">
      <freejoint/>
      <geom name="cube" type="box" size="0.05 0.05 0.05" mass="1"/>
    </body>
  </worldbody>
</mujoco>
