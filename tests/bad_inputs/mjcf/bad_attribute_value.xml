<?xml version="1.0"?>
<!-- a geom size that is not a number -->
<mujoco model="box">
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="box" pos="0 0 0.2">
      <freejoint/>
      <geom name="cube" type="box" size="0.05 abc 0.05" mass="1"/>
    </body>
  </worldbody>
</mujoco>
