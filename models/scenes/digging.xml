<!--
  furrow scene: digging: soil bed, trowel standing in a rack, bucket.
  Geometry table and reachability check: README.md in this folder.
  The robot comes from ../tiago/tiago_body.xml (base_footprint = world, fixed base); the
  robot's qpos (10 values) comes first, then the free objects in the order listed below.
  Free objects: trowel (body frame = handle centre; grasp it there, blade points down -z).
  Fixed: bed, rack, bucket.
-->
<mujoco model="digging">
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
    <!-- raised bed: wooden box, 10 cm of soil on top (surface z = 0.5), deeper than any scoop -->
    <body name="bed" pos="0.56 -0.24 0">
      <geom name="bed_box" class="wood" type="box" size="0.24 0.26 0.2" pos="0 0 0.2"/>
      <geom name="bed_soil" class="soil" type="box" size="0.235 0.255 0.05" pos="0 0 0.45"/>
      <site name="bed_grid_centre" pos="-0.01 -0.01 0.5" size="0.01" group="4"/>
    </body>
    <!-- tool rack: post with a cup; the trowel stands blade-down in the cup -->
    <body name="rack" pos="0.32 -0.63 0">
      <geom name="rack_post" class="metal" type="box" size="0.03 0.03 0.25" pos="0 0 0.25"/>
      <geom name="rack_cup_floor" class="metal" type="box" size="0.06 0.035 0.005" pos="0 0 0.505"/>
      <geom name="rack_cup_wall_px" class="metal" type="box" size="0.004 0.035 0.03" pos="0.056 0 0.54"/>
      <geom name="rack_cup_wall_nx" class="metal" type="box" size="0.004 0.035 0.03" pos="-0.056 0 0.54"/>
      <geom name="rack_cup_wall_py" class="metal" type="box" size="0.06 0.004 0.03" pos="0 0.031 0.54"/>
      <geom name="rack_cup_wall_ny" class="metal" type="box" size="0.06 0.004 0.03" pos="0 -0.031 0.54"/>
    </body>
    <!-- trowel (free): body frame at the handle centre, handle along +z, blade below -->
    <body name="trowel" pos="0.32 -0.63 0.681">
      <freejoint name="trowel_free"/>
      <geom name="trowel_handle" class="wood" type="capsule" size="0.015 0.055" mass="0.12"/>
      <geom name="trowel_neck" class="metal" type="cylinder" size="0.006 0.01" pos="0 0 -0.07" mass="0.02"/>
      <geom name="trowel_blade" class="metal" type="box" size="0.035 0.004 0.05" pos="0 0 -0.12" mass="0.18"/>
      <site name="trowel_grasp" pos="0 0 0" size="0.01" group="4"/>
      <site name="trowel_tip" pos="0 0 -0.17" size="0.01" group="4"/>
    </body>
    <!-- bucket (fixed): open cylinder from 10 wall boxes on a floor disc -->
    <body name="bucket" pos="0.1 -0.64 0">
      <geom name="bucket_floor" class="plastic" type="cylinder" size="0.12 0.005" pos="0 0 0.005"/>
      <geom name="bucket_wall_0" class="plastic" type="box" size="0.004 0.04099 0.17" pos="0.12 0 0.18" euler="0 0 0.00000"/>
      <geom name="bucket_wall_1" class="plastic" type="box" size="0.004 0.04099 0.17" pos="0.097082 0.070534 0.18" euler="0 0 0.62832"/>
      <geom name="bucket_wall_2" class="plastic" type="box" size="0.004 0.04099 0.17" pos="0.037082 0.114127 0.18" euler="0 0 1.25664"/>
      <geom name="bucket_wall_3" class="plastic" type="box" size="0.004 0.04099 0.17" pos="-0.037082 0.114127 0.18" euler="0 0 1.88496"/>
      <geom name="bucket_wall_4" class="plastic" type="box" size="0.004 0.04099 0.17" pos="-0.097082 0.070534 0.18" euler="0 0 2.51327"/>
      <geom name="bucket_wall_5" class="plastic" type="box" size="0.004 0.04099 0.17" pos="-0.12 0 0.18" euler="0 0 3.14159"/>
      <geom name="bucket_wall_6" class="plastic" type="box" size="0.004 0.04099 0.17" pos="-0.097082 -0.070534 0.18" euler="0 0 3.76991"/>
      <geom name="bucket_wall_7" class="plastic" type="box" size="0.004 0.04099 0.17" pos="-0.037082 -0.114127 0.18" euler="0 0 4.39823"/>
      <geom name="bucket_wall_8" class="plastic" type="box" size="0.004 0.04099 0.17" pos="0.037082 -0.114127 0.18" euler="0 0 5.02655"/>
      <geom name="bucket_wall_9" class="plastic" type="box" size="0.004 0.04099 0.17" pos="0.097082 -0.070534 0.18" euler="0 0 5.65487"/>
      <site name="bucket_drop" pos="0 0 0.35" size="0.01" group="4"/>
    </body>
    <camera name="front" pos="1.75 -1.25 1.6" xyaxes="0.5755 0.8178 -0.0000 -0.4389 0.3089 0.8438" fovy="45"/>
    <camera name="side" pos="0.35 -2.6 1.25" xyaxes="0.9998 -0.0217 0.0000 0.0063 0.2910 0.9567" fovy="45"/>
    <camera name="top" pos="0.35 -0.3 3" xyaxes="1.0000 0.0000 0.0000 -0.0000 1.0000 0.0000" fovy="45"/>
    <camera name="back" pos="-1.3 0.9 1.8" xyaxes="-0.5767 -0.8170 0.0000 0.4207 -0.2970 0.8572" fovy="45"/>
  </worldbody>

  <contact>
    <!-- the executor carries a grasped object kinematically (sim/src/held_objects.h): the
         hand neither pushes nor squeezes the object it picks up, so approaching it cannot
         knock it out of place; the arm and the rest of the scene still collide with it -->
    <exclude body1="gripper_link" body2="trowel"/>
    <exclude body1="gripper_right_finger_link" body2="trowel"/>
    <exclude body1="gripper_left_finger_link" body2="trowel"/>
    <!-- pairs MuJoCo's filter always rejects (both welded to the world): excluded, they cost
         the broadphase nothing (models/scenes/README.md, What collides) -->
    <exclude body1="world" body2="bed"/>
    <exclude body1="world" body2="rack"/>
    <exclude body1="world" body2="bucket"/>
    <exclude body1="base_link" body2="bed"/>
    <exclude body1="base_link" body2="rack"/>
    <exclude body1="base_link" body2="bucket"/>
    <exclude body1="torso_fixed_link" body2="bed"/>
    <exclude body1="torso_fixed_link" body2="rack"/>
    <exclude body1="torso_fixed_link" body2="bucket"/>
    <exclude body1="bed" body2="rack"/>
    <exclude body1="bed" body2="bucket"/>
    <exclude body1="rack" body2="bucket"/>
  </contact>

  <keyframe>
    <!-- robot home (torso 0.15; arm 0.20 -1.34 -0.20 1.94 -1.57 1.37 0; fingers 0.02), then
         every free object at its home pose (pos, quat w x y z) -->
    <key name="home"
         qpos="0.15 0.2 -1.34 -0.2 1.94 -1.57 1.37 0 0.02 0.02
              0.32 -0.63 0.681 1 0 0 0"
         ctrl="0.15 0.2 -1.34 -0.2 1.94 -1.57 1.37 0 0.02 0.02"/>
  </keyframe>
</mujoco>
