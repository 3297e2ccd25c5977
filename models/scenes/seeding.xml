<!--
  furrow scene: seeding: seed tray on a stand, soil bed with 25 holes at the target grid.
  Geometry table and reachability check: README.md in this folder.
  The robot comes from ../tiago/tiago_body.xml (base_footprint = world, fixed base); the
  robot's qpos (10 values) comes first, then the free objects in the order listed below.
  Free objects: seed. Fixed: bed (holes are non-colliding markers), seed_tray (the other seeds
  are markers).
-->
<mujoco model="seeding">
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
      <!-- the holes collide with nothing: in a body of their own, which the broadphase skips
           (models/scenes/README.md, What collides) -->
      <body name="bed_holes">
        <geom name="hole_0" class="marker" type="cylinder" size="0.018 0.0005" pos="-0.120 -0.180 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_1" class="marker" type="cylinder" size="0.018 0.0005" pos="-0.120 -0.120 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_2" class="marker" type="cylinder" size="0.018 0.0005" pos="-0.120 -0.060 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_3" class="marker" type="cylinder" size="0.018 0.0005" pos="-0.120 0.000 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_4" class="marker" type="cylinder" size="0.018 0.0005" pos="-0.120 0.060 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_5" class="marker" type="cylinder" size="0.018 0.0005" pos="-0.060 -0.180 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_6" class="marker" type="cylinder" size="0.018 0.0005" pos="-0.060 -0.120 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_7" class="marker" type="cylinder" size="0.018 0.0005" pos="-0.060 -0.060 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_8" class="marker" type="cylinder" size="0.018 0.0005" pos="-0.060 0.000 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_9" class="marker" type="cylinder" size="0.018 0.0005" pos="-0.060 0.060 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_10" class="marker" type="cylinder" size="0.018 0.0005" pos="0.000 -0.180 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_11" class="marker" type="cylinder" size="0.018 0.0005" pos="0.000 -0.120 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_12" class="marker" type="cylinder" size="0.018 0.0005" pos="0.000 -0.060 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_13" class="marker" type="cylinder" size="0.018 0.0005" pos="0.000 0.000 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_14" class="marker" type="cylinder" size="0.018 0.0005" pos="0.000 0.060 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_15" class="marker" type="cylinder" size="0.018 0.0005" pos="0.060 -0.180 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_16" class="marker" type="cylinder" size="0.018 0.0005" pos="0.060 -0.120 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_17" class="marker" type="cylinder" size="0.018 0.0005" pos="0.060 -0.060 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_18" class="marker" type="cylinder" size="0.018 0.0005" pos="0.060 0.000 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_19" class="marker" type="cylinder" size="0.018 0.0005" pos="0.060 0.060 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_20" class="marker" type="cylinder" size="0.018 0.0005" pos="0.120 -0.180 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_21" class="marker" type="cylinder" size="0.018 0.0005" pos="0.120 -0.120 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_22" class="marker" type="cylinder" size="0.018 0.0005" pos="0.120 -0.060 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_23" class="marker" type="cylinder" size="0.018 0.0005" pos="0.120 0.000 0.5005" rgba="0.12 0.07 0.04 1"/>
        <geom name="hole_24" class="marker" type="cylinder" size="0.018 0.0005" pos="0.120 0.060 0.5005" rgba="0.12 0.07 0.04 1"/>
      </body>
    </body>
    <!-- seed tray on a stand: plate with a low rim. 0.18 x 0.20: with the former 0.14 depth
         the rim at y -0.514 lay under the finger pads of the top-down grasp at the seed,
         9-11 mm deep. The seed to plant lies 3 cm or more inside the rim from the open fingers
         (at x 0.13 a person's 3 mm repeatability put a finger on the rim) -->
    <body name="seed_tray" pos="0.18 -0.58 0">
      <geom name="tray_stand" class="metal" type="box" size="0.04 0.04 0.245" pos="0 0 0.245"/>
      <geom name="tray_plate" class="plastic" type="box" size="0.09 0.1 0.005" pos="0 0 0.495" rgba="0.15 0.15 0.15 1"/>
      <geom name="tray_rim_px" class="plastic" type="box" size="0.004 0.1 0.01" pos="0.086 0 0.51" rgba="0.15 0.15 0.15 1"/>
      <geom name="tray_rim_nx" class="plastic" type="box" size="0.004 0.1 0.01" pos="-0.086 0 0.51" rgba="0.15 0.15 0.15 1"/>
      <geom name="tray_rim_py" class="plastic" type="box" size="0.09 0.004 0.01" pos="0 0.096 0.51" rgba="0.15 0.15 0.15 1"/>
      <geom name="tray_rim_ny" class="plastic" type="box" size="0.09 0.004 0.01" pos="0 -0.096 0.51" rgba="0.15 0.15 0.15 1"/>
      <!-- the other seeds collide with nothing: in a body of their own, which the broadphase skips
           (models/scenes/README.md, What collides) -->
      <body name="tray_seeds">
        <geom name="tray_seed_2" class="marker" type="sphere" size="0.008" pos="0.01 0.03 0.508" rgba="0.85 0.75 0.45 1"/>
        <geom name="tray_seed_3" class="marker" type="sphere" size="0.008" pos="0.04 0.03 0.508" rgba="0.85 0.75 0.45 1"/>
        <geom name="tray_seed_4" class="marker" type="sphere" size="0.008" pos="-0.05 -0.03 0.508" rgba="0.85 0.75 0.45 1"/>
        <geom name="tray_seed_5" class="marker" type="sphere" size="0.008" pos="-0.02 -0.03 0.508" rgba="0.85 0.75 0.45 1"/>
        <geom name="tray_seed_6" class="marker" type="sphere" size="0.008" pos="0.01 -0.03 0.508" rgba="0.85 0.75 0.45 1"/>
        <geom name="tray_seed_7" class="marker" type="sphere" size="0.008" pos="0.04 -0.03 0.508" rgba="0.85 0.75 0.45 1"/>
      </body>
    </body>
    <!-- the seed to plant (free): a small sphere in the tray. condim 6 with 1 mm rolling
         friction: a seed does not roll on soft soil (with condim 4 a sphere dropped with the
         hand's few cm/s keeps rolling for ever on the frictionless-rolling soil box) -->
    <body name="seed" pos="0.16 -0.55 0.509">
      <freejoint name="seed_free"/>
      <geom name="seed" type="sphere" size="0.008" mass="0.005" rgba="0.85 0.75 0.45 1" condim="6"
            friction="1 0.005 0.001"/>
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
    <exclude body1="gripper_link" body2="seed"/>
    <exclude body1="gripper_right_finger_link" body2="seed"/>
    <exclude body1="gripper_left_finger_link" body2="seed"/>
    <!-- pairs MuJoCo's filter always rejects (both welded to the world): excluded, they cost
         the broadphase nothing (models/scenes/README.md, What collides) -->
    <exclude body1="world" body2="bed"/>
    <exclude body1="world" body2="bed_holes"/>
    <exclude body1="world" body2="seed_tray"/>
    <exclude body1="world" body2="tray_seeds"/>
    <exclude body1="base_link" body2="bed"/>
    <exclude body1="base_link" body2="seed_tray"/>
    <exclude body1="torso_fixed_link" body2="bed"/>
    <exclude body1="torso_fixed_link" body2="seed_tray"/>
    <exclude body1="bed" body2="seed_tray"/>
  </contact>

  <keyframe>
    <!-- robot home (torso 0.15; arm 0.20 -1.34 -0.20 1.94 -1.57 1.37 0; fingers 0.02), then
         every free object at its home pose (pos, quat w x y z) -->
    <key name="home"
         qpos="0.15 0.2 -1.34 -0.2 1.94 -1.57 1.37 0 0.02 0.02
              0.16 -0.55 0.509 1 0 0 0"
         ctrl="0.15 0.2 -1.34 -0.2 1.94 -1.57 1.37 0 0.02 0.02"/>
  </keyframe>
</mujoco>
