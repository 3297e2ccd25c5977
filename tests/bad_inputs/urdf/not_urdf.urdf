<?xml version="1.0"?>
<!-- an MJCF file given as a URDF -->
<mujoco model="x"><worldbody/></mujoco>
