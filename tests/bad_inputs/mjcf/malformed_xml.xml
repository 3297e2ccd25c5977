<?xml version="1.0"?>
<!-- the body element is never closed -->
<mujoco model="box">
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="box" pos="0 0 0.2">
      <freejoint/>
      <geom name="cube" type="box" size="0.05 0.05 0.05" mass="1"/>
  </worldbody>
</mujoco>
