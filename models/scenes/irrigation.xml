<!--
  furrow scene: irrigation: watering can on a stand, soil bed with 5 seed rows (x = grid x values).
  Geometry table and reachability check: README.md in this folder.
  The robot comes from ../tiago/tiago_body.xml (base_footprint = world, fixed base); the
  robot's qpos (10 values) comes first, then the free objects in the order listed below.
  Free objects: watering_can (body frame = bottom centre; handle on top at z 0.22, grasp site
  can_grasp; spout along +x). Fixed: bed (sprouts are non-colliding markers), can_stand.
-->
<mujoco model="irrigation">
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
      <!-- the sprouts collide with nothing: in a body of their own, which the broadphase skips
           (models/scenes/README.md, What collides) -->
      <body name="bed_sprouts">
        <geom name="sprout_0_0" class="marker" type="capsule" size="0.004 0.012" pos="-0.120 -0.2100 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_0_1" class="marker" type="capsule" size="0.004 0.012" pos="-0.120 -0.1725 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_0_2" class="marker" type="capsule" size="0.004 0.012" pos="-0.120 -0.1350 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_0_3" class="marker" type="capsule" size="0.004 0.012" pos="-0.120 -0.0975 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_0_4" class="marker" type="capsule" size="0.004 0.012" pos="-0.120 -0.0600 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_0_5" class="marker" type="capsule" size="0.004 0.012" pos="-0.120 -0.0225 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_0_6" class="marker" type="capsule" size="0.004 0.012" pos="-0.120 0.0150 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_0_7" class="marker" type="capsule" size="0.004 0.012" pos="-0.120 0.0525 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_0_8" class="marker" type="capsule" size="0.004 0.012" pos="-0.120 0.0900 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_1_0" class="marker" type="capsule" size="0.004 0.012" pos="-0.060 -0.2100 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_1_1" class="marker" type="capsule" size="0.004 0.012" pos="-0.060 -0.1725 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_1_2" class="marker" type="capsule" size="0.004 0.012" pos="-0.060 -0.1350 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_1_3" class="marker" type="capsule" size="0.004 0.012" pos="-0.060 -0.0975 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_1_4" class="marker" type="capsule" size="0.004 0.012" pos="-0.060 -0.0600 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_1_5" class="marker" type="capsule" size="0.004 0.012" pos="-0.060 -0.0225 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_1_6" class="marker" type="capsule" size="0.004 0.012" pos="-0.060 0.0150 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_1_7" class="marker" type="capsule" size="0.004 0.012" pos="-0.060 0.0525 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_1_8" class="marker" type="capsule" size="0.004 0.012" pos="-0.060 0.0900 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_2_0" class="marker" type="capsule" size="0.004 0.012" pos="0.000 -0.2100 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_2_1" class="marker" type="capsule" size="0.004 0.012" pos="0.000 -0.1725 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_2_2" class="marker" type="capsule" size="0.004 0.012" pos="0.000 -0.1350 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_2_3" class="marker" type="capsule" size="0.004 0.012" pos="0.000 -0.0975 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_2_4" class="marker" type="capsule" size="0.004 0.012" pos="0.000 -0.0600 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_2_5" class="marker" type="capsule" size="0.004 0.012" pos="0.000 -0.0225 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_2_6" class="marker" type="capsule" size="0.004 0.012" pos="0.000 0.0150 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_2_7" class="marker" type="capsule" size="0.004 0.012" pos="0.000 0.0525 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_2_8" class="marker" type="capsule" size="0.004 0.012" pos="0.000 0.0900 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_3_0" class="marker" type="capsule" size="0.004 0.012" pos="0.060 -0.2100 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_3_1" class="marker" type="capsule" size="0.004 0.012" pos="0.060 -0.1725 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_3_2" class="marker" type="capsule" size="0.004 0.012" pos="0.060 -0.1350 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_3_3" class="marker" type="capsule" size="0.004 0.012" pos="0.060 -0.0975 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_3_4" class="marker" type="capsule" size="0.004 0.012" pos="0.060 -0.0600 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_3_5" class="marker" type="capsule" size="0.004 0.012" pos="0.060 -0.0225 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_3_6" class="marker" type="capsule" size="0.004 0.012" pos="0.060 0.0150 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_3_7" class="marker" type="capsule" size="0.004 0.012" pos="0.060 0.0525 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_3_8" class="marker" type="capsule" size="0.004 0.012" pos="0.060 0.0900 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_4_0" class="marker" type="capsule" size="0.004 0.012" pos="0.120 -0.2100 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_4_1" class="marker" type="capsule" size="0.004 0.012" pos="0.120 -0.1725 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_4_2" class="marker" type="capsule" size="0.004 0.012" pos="0.120 -0.1350 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_4_3" class="marker" type="capsule" size="0.004 0.012" pos="0.120 -0.0975 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_4_4" class="marker" type="capsule" size="0.004 0.012" pos="0.120 -0.0600 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_4_5" class="marker" type="capsule" size="0.004 0.012" pos="0.120 -0.0225 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_4_6" class="marker" type="capsule" size="0.004 0.012" pos="0.120 0.0150 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_4_7" class="marker" type="capsule" size="0.004 0.012" pos="0.120 0.0525 0.512" rgba="0.3 0.7 0.2 1"/>
        <geom name="sprout_4_8" class="marker" type="capsule" size="0.004 0.012" pos="0.120 0.0900 0.512" rgba="0.3 0.7 0.2 1"/>
      </body>
    </body>
    <!-- stand for the watering can -->
    <body name="can_stand" pos="0.36 -0.62 0">
      <geom name="can_stand_post" class="metal" type="box" size="0.04 0.04 0.22" pos="0 0 0.22"/>
      <geom name="can_stand_top" class="metal" type="box" size="0.09 0.09 0.005" pos="0 0 0.445"/>
    </body>
    <!-- watering can (free): body frame at the bottom centre; spout along its +x; top handle
         along x. It stands turned by 0.3985 rad about z, so that its spout points along the
         tool's y axis when the hand takes it from above (the hand turned toward the stand):
         the rose then sits beside the hand, not farther out or nearer in (models/tasks/irrigation.yaml) -->
    <body name="watering_can" pos="0.36 -0.62 0.451" quat="0.55350 0 0 0.83285">
      <freejoint name="watering_can_free"/>
      <geom name="can_body" type="cylinder" size="0.06 0.08" pos="0 0 0.08" mass="0.35" rgba="0.1 0.55 0.3 1"/>
      <geom name="can_spout" type="capsule" size="0.008" fromto="0.05 0 0.05 0.08 0 0.10" mass="0.03" rgba="0.1 0.55 0.3 1"/>
      <geom name="can_rose" type="cylinder" size="0.016 0.006" pos="0.084 0 0.106" euler="0 1.0 0" mass="0.01" rgba="0.1 0.45 0.25 1"/>
      <geom name="can_handle_post_a" type="box" size="0.006 0.006 0.03" pos="0.035 0 0.19" mass="0.01" rgba="0.1 0.45 0.25 1"/>
      <geom name="can_handle_post_b" type="box" size="0.006 0.006 0.03" pos="-0.035 0 0.19" mass="0.01" rgba="0.1 0.45 0.25 1"/>
      <geom name="can_handle" type="capsule" size="0.01 0.035" pos="0 0 0.22" euler="0 1.5707963 0" mass="0.02" rgba="0.1 0.45 0.25 1"/>
      <site name="can_grasp" pos="0 0 0.22" size="0.01" group="4"/>
      <site name="can_spout_tip" pos="0.09 0 0.11" size="0.01" group="4"/>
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
    <exclude body1="gripper_link" body2="watering_can"/>
    <exclude body1="gripper_right_finger_link" body2="watering_can"/>
    <exclude body1="gripper_left_finger_link" body2="watering_can"/>
    <!-- pairs MuJoCo's filter always rejects (both welded to the world): excluded, they cost
         the broadphase nothing (models/scenes/README.md, What collides) -->
    <exclude body1="world" body2="bed"/>
    <exclude body1="world" body2="bed_sprouts"/>
    <exclude body1="world" body2="can_stand"/>
    <exclude body1="base_link" body2="bed"/>
    <exclude body1="base_link" body2="can_stand"/>
    <exclude body1="torso_fixed_link" body2="bed"/>
    <exclude body1="torso_fixed_link" body2="can_stand"/>
    <exclude body1="bed" body2="can_stand"/>
  </contact>

  <keyframe>
    <!-- robot home (torso 0.15; arm 0.20 -1.34 -0.20 1.94 -1.57 1.37 0; fingers 0.02), then
         every free object at its home pose (pos, quat w x y z) -->
    <key name="home"
         qpos="0.15 0.2 -1.34 -0.2 1.94 -1.57 1.37 0 0.02 0.02
              0.36 -0.62 0.451 0.55350 0 0 0.83285"
         ctrl="0.15 0.2 -1.34 -0.2 1.94 -1.57 1.37 0 0.02 0.02"/>
  </keyframe>
</mujoco>
