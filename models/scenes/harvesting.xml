<!--
  furrow scene: harvesting: vertical trellis with a 5 x 5 plane of fruit positions, one fruit, a crate.
  Geometry table and reachability check: README.md in this folder.
  The robot comes from ../tiago/tiago_body.xml (base_footprint = world, fixed base); the
  robot's qpos (10 values) comes first, then the free objects in the order listed below.
  Free objects: fruit (held at its target by the executor until detached, see README.md).
  Fixed: support (trellis), crate.
-->
<mujoco model="harvesting">
  <include file="../tiago/tiago_body.xml"/>

  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.55 0.55 0.5"
             rgb2="0.45 0.45 0.42" width="512" height="512"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8"/>
    <texture name="sky_tex" type="skybox" builtin="gradient" rgb1="0.65 0.78 0.92"
             rgb2="0.25 0.35 0.5" width="256" height="256"/>
    <texture name="soil_tex" type="2d" builtin="flat" mark="random" random="0.25"
             rgb1="0.36 0.24 0.14" markrgb="0.25 0.16 0.09" width="256" height="256"/>
    <material name="soil_mat" texture="soil_tex" texrepeat="3 3"/>
  </asset>

  <default>
    <default class="scene">
      <geom contype="1" conaffinity="1" condim="3"/>
      <default class="wood"><geom rgba="0.62 0.45 0.27 1"/></default>
      <default class="soil"><geom material="soil_mat"/></default>
      <default class="metal"><geom rgba="0.55 0.57 0.6 1"/></default>
      <default class="plastic"><geom rgba="0.15 0.35 0.7 1"/></default>
      <default class="plant"><geom rgba="0.2 0.55 0.15 1"/></default>
      <!-- markers drawn on a surface: no collision -->
      <default class="marker"><geom contype="0" conaffinity="0" group="1"/></default>
    </default>
  </default>

  <worldbody>
    <light name="sun" pos="1 -1 3" dir="-0.3 0.3 -1" directional="true" diffuse="0.7 0.7 0.7"
           specular="0.1 0.1 0.1"/>
    <light name="fill" pos="2 -2 2" dir="-1 1 -0.6" directional="true" diffuse="0.3 0.3 0.3"
           castshadow="false"/>
    <geom name="floor" type="plane" size="4 4 0.05" material="floor_mat"/>
    <!-- vertical support (trellis): two posts and five horizontal wires, one per grid row;
         the 5 x 5 fruit target plane is x = 0.6, y -0.4 .. -0.1, z 0.7 .. 1 -->
    <body name="support" pos="0.88 0 0">
      <geom name="support_post_a" class="wood" type="box" size="0.025 0.025 0.6" pos="0 0.12 0.6"/>
      <geom name="support_post_b" class="wood" type="box" size="0.025 0.025 0.6" pos="0 -0.62 0.6"/>
      <geom name="support_wire_0" class="metal" type="capsule" size="0.003" fromto="0 0.1 0.775 0 -0.6 0.775"/>
      <geom name="support_wire_1" class="metal" type="capsule" size="0.003" fromto="0 0.1 0.835 0 -0.6 0.835"/>
      <geom name="support_wire_2" class="metal" type="capsule" size="0.003" fromto="0 0.1 0.895 0 -0.6 0.895"/>
      <geom name="support_wire_3" class="metal" type="capsule" size="0.003" fromto="0 0.1 0.955 0 -0.6 0.955"/>
      <geom name="support_wire_4" class="metal" type="capsule" size="0.003" fromto="0 0.1 1.015 0 -0.6 1.015"/>
      <site name="fruit_row_0" pos="-0.20 -0.4 0.85" size="0.01" group="4"/>
      <site name="fruit_row_1" pos="-0.20 -0.325 0.85" size="0.01" group="4"/>
      <site name="fruit_row_2" pos="-0.20 -0.25 0.85" size="0.01" group="4"/>
      <site name="fruit_row_3" pos="-0.20 -0.175 0.85" size="0.01" group="4"/>
      <site name="fruit_row_4" pos="-0.20 -0.1 0.85" size="0.01" group="4"/>
    </body>
    <!-- the fruit (free): until it is detached the executor holds it at its target with a
         per-episode force (xfrc_applied); at home it is at the middle target. Its stem is
         part of the fruit body and points up to the wire -->
    <body name="fruit" pos="0.68 -0.25 0.82">
      <freejoint name="fruit_free"/>
      <geom name="fruit" type="sphere" size="0.035" mass="0.1" rgba="0.85 0.12 0.08 1"/>
      <geom name="fruit_stem" type="capsule" size="0.003 0.015" pos="0 0 0.05" mass="0.002" rgba="0.2 0.55 0.15 1"/>
      <site name="fruit_centre" pos="0 0 0" size="0.01" group="4"/>
    </body>
    <!-- crate on a stand (fixed): floor and four walls -->
    <body name="crate" pos="0.3 -0.58 0">
      <geom name="crate_stand" class="metal" type="box" size="0.05 0.05 0.145" pos="0 0 0.145"/>
      <geom name="crate_floor" class="wood" type="box" size="0.15 0.11 0.005" pos="0 0 0.295"/>
      <geom name="crate_wall_px" class="wood" type="box" size="0.005 0.11 0.05" pos="0.145 0 0.35"/>
      <geom name="crate_wall_nx" class="wood" type="box" size="0.005 0.11 0.05" pos="-0.145 0 0.35"/>
      <geom name="crate_wall_py" class="wood" type="box" size="0.15 0.005 0.05" pos="0 0.105 0.35"/>
      <geom name="crate_wall_ny" class="wood" type="box" size="0.15 0.005 0.05" pos="0 -0.105 0.35"/>
      <site name="crate_drop" pos="0 0 0.45" size="0.01" group="4"/>
    </body>
    <camera name="front" pos="1.75 -1.25 1.6" xyaxes="0.5900 0.8074 -0.0000 -0.3939 0.2879 0.8729" fovy="45"/>
    <camera name="side" pos="0.35 -2.6 1.25" xyaxes="0.9991 -0.0434 0.0000 0.0101 0.2321 0.9726" fovy="45"/>
    <camera name="top" pos="0.35 -0.3 3" xyaxes="1.0000 0.0000 0.0000 -0.0000 1.0000 0.0000" fovy="45"/>
    <camera name="back" pos="-1.3 0.9 1.8" xyaxes="-0.5655 -0.8247 0.0000 0.3796 -0.2603 0.8878" fovy="45"/>
  </worldbody>

  <contact>
    <!-- the executor carries a grasped object kinematically (sim/src/held_objects.h): the
         hand neither pushes nor squeezes the object it picks up, so approaching it cannot
         knock it out of place; the arm and the rest of the scene still collide with it -->
    <exclude body1="gripper_link" body2="fruit"/>
    <exclude body1="gripper_right_finger_link" body2="fruit"/>
    <exclude body1="gripper_left_finger_link" body2="fruit"/>
    <!-- pairs MuJoCo's filter always rejects (both welded to the world): excluded, they cost
         the broadphase nothing (models/scenes/README.md, What collides) -->
    <exclude body1="world" body2="support"/>
    <exclude body1="world" body2="crate"/>
    <exclude body1="base_link" body2="support"/>
    <exclude body1="base_link" body2="crate"/>
    <exclude body1="torso_fixed_link" body2="support"/>
    <exclude body1="torso_fixed_link" body2="crate"/>
    <exclude body1="support" body2="crate"/>
  </contact>

  <keyframe>
    <!-- robot home (torso 0.15; arm 0.20 -1.34 -0.20 1.94 -1.57 1.37 0; fingers 0.02), then
         every free object at its home pose (pos, quat w x y z) -->
    <key name="home"
         qpos="0.15 0.2 -1.34 -0.2 1.94 -1.57 1.37 0 0.02 0.02
              0.68 -0.25 0.82 1 0 0 0"
         ctrl="0.15 0.2 -1.34 -0.2 1.94 -1.57 1.37 0 0.02 0.02"/>
  </keyframe>
</mujoco>
