<!--
  furrow Tiago, full model: the robot of tiago_body.xml on an empty floor, with cameras and the
  home keyframe. Scenes under ../scenes/ include tiago_body.xml the same way.
-->
<mujoco model="tiago">
  <include file="tiago_body.xml"/>

  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.55 0.55 0.5"
             rgb2="0.45 0.45 0.42" width="512" height="512"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8"/>
  </asset>

  <worldbody>
    <light name="sun" pos="1 -1 3" dir="-0.3 0.3 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="4 4 0.05" material="floor_mat"/>
    <camera name="front" pos="2.3 -1.1 1.5" xyaxes="0.43 0.90 0 -0.33 0.16 0.93"/>
    <camera name="side" pos="0.3 -2.6 1.2" xyaxes="1 0 0 0 0.2 0.98"/>
    <camera name="top" pos="0.3 -0.3 3.2" xyaxes="1 0 0 0 1 0"/>
  </worldbody>

  <keyframe>
    <!-- torso 0.15; arm 0.20 -1.34 -0.20 1.94 -1.57 1.37 0; fingers 0.02 each (4 cm open) -->
    <key name="home"
         qpos="0.15 0.2 -1.34 -0.2 1.94 -1.57 1.37 0 0.02 0.02"
         ctrl="0.15 0.2 -1.34 -0.2 1.94 -1.57 1.37 0 0.02 0.02"/>
  </keyframe>
</mujoco>
