<!--
  furrow scene: session 3: tomato plant with stems, leaves and five fruits in 3-D, a crate.
  Geometry table and reachability check: README.md in this folder.
  The robot comes from ../tiago/tiago_body.xml (base_footprint = world, fixed base); the
  robot's qpos (10 values) comes first, then the free objects in the order listed below.
  Free objects: fruit_0 .. fruit_4 (held at their anchors fruit_N_anchor by the executor until
  detached, see README.md). Fixed: plant (pot, stake, stems, leaves), crate.
-->
<mujoco model="harvesting_plant">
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
    <!-- tomato plant in a pot: main stem, side stems to each fruit, leaves. Stems and pot
         collide; leaves are thin collidable ellipsoids away from the fruit fronts -->
    <body name="plant" pos="0.8 -0.25 0">
      <geom name="pot" type="cylinder" size="0.12 0.13" pos="0 0 0.13" rgba="0.6 0.3 0.15 1"/>
      <geom name="pot_soil" class="soil" type="cylinder" size="0.11 0.005" pos="0 0 0.26"/>
      <geom name="stake" class="wood" type="cylinder" size="0.008 0.5" pos="0.03 0.03 0.75"/>
      <geom name="main_stem" class="plant" type="capsule" size="0.012" fromto="0 0 0.26 0 0 1.15"/>
      <geom name="side_stem_0" class="plant" type="capsule" size="0.005" fromto="0 0 0.88 -0.17 -0.0595 0.865"/>
      <geom name="pedicel_0" class="plant" type="capsule" size="0.0025" fromto="-0.17 -0.0595 0.865 -0.2 -0.07 0.827" contype="0" conaffinity="0"/>
      <site name="fruit_0_anchor" pos="-0.2 -0.07 0.78" size="0.008" group="4"/>
      <geom name="side_stem_1" class="plant" type="capsule" size="0.005" fromto="0 0 0.96 -0.1445 0.0595 0.945"/>
      <geom name="pedicel_1" class="plant" type="capsule" size="0.0025" fromto="-0.1445 0.0595 0.945 -0.17 0.07 0.907" contype="0" conaffinity="0"/>
      <site name="fruit_1_anchor" pos="-0.17 0.07 0.86" size="0.008" group="4"/>
      <geom name="side_stem_2" class="plant" type="capsule" size="0.005" fromto="0 0 1.06 -0.187 -0.0935 1.045"/>
      <geom name="pedicel_2" class="plant" type="capsule" size="0.0025" fromto="-0.187 -0.0935 1.045 -0.22 -0.11 1.007" contype="0" conaffinity="0"/>
      <site name="fruit_2_anchor" pos="-0.22 -0.11 0.96" size="0.008" group="4"/>
      <geom name="side_stem_3" class="plant" type="capsule" size="0.005" fromto="0 0 1.14 -0.136 -0.0085 1.125"/>
      <geom name="pedicel_3" class="plant" type="capsule" size="0.0025" fromto="-0.136 -0.0085 1.125 -0.16 -0.01 1.087" contype="0" conaffinity="0"/>
      <site name="fruit_3_anchor" pos="-0.16 -0.01 1.04" size="0.008" group="4"/>
      <geom name="side_stem_4" class="plant" type="capsule" size="0.005" fromto="0 0 0.82 -0.17 0.1105 0.805"/>
      <geom name="pedicel_4" class="plant" type="capsule" size="0.0025" fromto="-0.17 0.1105 0.805 -0.2 0.13 0.767" contype="0" conaffinity="0"/>
      <site name="fruit_4_anchor" pos="-0.2 0.13 0.72" size="0.008" group="4"/>
      <geom name="leaf_0" class="plant" type="ellipsoid" size="0.07 0.035 0.004" pos="0.1 0.12 0.55" euler="0.2 0 0.6" rgba="0.25 0.6 0.2 1"/>
      <geom name="leaf_1" class="plant" type="ellipsoid" size="0.07 0.035 0.004" pos="-0.12 0.05 0.65" euler="0.2 0 2.5" rgba="0.25 0.6 0.2 1"/>
      <geom name="leaf_2" class="plant" type="ellipsoid" size="0.07 0.035 0.004" pos="0.08 0.14 0.92" euler="0.2 0 0.9" rgba="0.25 0.6 0.2 1"/>
      <geom name="leaf_3" class="plant" type="ellipsoid" size="0.07 0.035 0.004" pos="-0.1 -0.1 0.82" euler="0.2 0 -2.3" rgba="0.25 0.6 0.2 1"/>
      <geom name="leaf_4" class="plant" type="ellipsoid" size="0.07 0.035 0.004" pos="0.05 -0.15 1.1" euler="0.2 0 -1.2" rgba="0.25 0.6 0.2 1"/>
      <geom name="leaf_5" class="plant" type="ellipsoid" size="0.07 0.035 0.004" pos="-0.06 0.13 1" euler="0.2 0 2" rgba="0.25 0.6 0.2 1"/>
      <geom name="leaf_6" class="plant" type="ellipsoid" size="0.07 0.035 0.004" pos="0.12 0.1 0.42" euler="0.2 0 0.4" rgba="0.25 0.6 0.2 1"/>
    </body>
    <body name="fruit_0" pos="0.6 -0.32 0.78">
      <freejoint name="fruit_0_free"/>
      <geom name="fruit_0" type="sphere" size="0.035" mass="0.1" rgba="0.85 0.12 0.08 1"/>
    </body>
    <body name="fruit_1" pos="0.63 -0.18 0.86">
      <freejoint name="fruit_1_free"/>
      <geom name="fruit_1" type="sphere" size="0.035" mass="0.1" rgba="0.85 0.12 0.08 1"/>
    </body>
    <body name="fruit_2" pos="0.58 -0.36 0.96">
      <freejoint name="fruit_2_free"/>
      <geom name="fruit_2" type="sphere" size="0.035" mass="0.1" rgba="0.85 0.12 0.08 1"/>
    </body>
    <body name="fruit_3" pos="0.64 -0.26 1.04">
      <freejoint name="fruit_3_free"/>
      <geom name="fruit_3" type="sphere" size="0.035" mass="0.1" rgba="0.85 0.12 0.08 1"/>
    </body>
    <body name="fruit_4" pos="0.6 -0.12 0.72">
      <freejoint name="fruit_4_free"/>
      <geom name="fruit_4" type="sphere" size="0.035" mass="0.1" rgba="0.85 0.12 0.08 1"/>
    </body>
    <!-- crate on a stand (fixed), as in harvesting.xml -->
    <body name="crate" pos="0.3 -0.58 0">
      <geom name="crate_stand" class="metal" type="box" size="0.05 0.05 0.145" pos="0 0 0.145"/>
      <geom name="crate_floor" class="wood" type="box" size="0.15 0.11 0.005" pos="0 0 0.295"/>
      <geom name="crate_wall_px" class="wood" type="box" size="0.005 0.11 0.05" pos="0.145 0 0.35"/>
      <geom name="crate_wall_nx" class="wood" type="box" size="0.005 0.11 0.05" pos="-0.145 0 0.35"/>
      <geom name="crate_wall_py" class="wood" type="box" size="0.15 0.005 0.05" pos="0 0.105 0.35"/>
      <geom name="crate_wall_ny" class="wood" type="box" size="0.15 0.005 0.05" pos="0 -0.105 0.35"/>
      <site name="crate_drop" pos="0 0 0.45" size="0.01" group="4"/>
    </body>
    <camera name="front" pos="1.75 -1.25 1.6" xyaxes="0.6051 0.7962 -0.0000 -0.3790 0.2881 0.8794" fovy="45"/>
    <camera name="side" pos="0.35 -2.6 1.25" xyaxes="0.9979 -0.0651 0.0000 0.0138 0.2116 0.9773" fovy="45"/>
    <camera name="top" pos="0.35 -0.3 3" xyaxes="1.0000 0.0000 0.0000 -0.0000 1.0000 0.0000" fovy="45"/>
    <camera name="back" pos="-1.3 0.9 1.8" xyaxes="-0.5547 -0.8321 0.0000 0.3633 -0.2422 0.8996" fovy="45"/>
  </worldbody>

  <contact>
    <!-- the executor carries a grasped object kinematically (sim/src/held_objects.h): the
         hand neither pushes nor squeezes the object it picks up, so approaching it cannot
         knock it out of place; the arm and the rest of the scene still collide with it -->
    <exclude body1="gripper_link" body2="fruit_0"/>
    <exclude body1="gripper_right_finger_link" body2="fruit_0"/>
    <exclude body1="gripper_left_finger_link" body2="fruit_0"/>
    <exclude body1="gripper_link" body2="fruit_1"/>
    <exclude body1="gripper_right_finger_link" body2="fruit_1"/>
    <exclude body1="gripper_left_finger_link" body2="fruit_1"/>
    <exclude body1="gripper_link" body2="fruit_2"/>
    <exclude body1="gripper_right_finger_link" body2="fruit_2"/>
    <exclude body1="gripper_left_finger_link" body2="fruit_2"/>
    <exclude body1="gripper_link" body2="fruit_3"/>
    <exclude body1="gripper_right_finger_link" body2="fruit_3"/>
    <exclude body1="gripper_left_finger_link" body2="fruit_3"/>
    <exclude body1="gripper_link" body2="fruit_4"/>
    <exclude body1="gripper_right_finger_link" body2="fruit_4"/>
    <exclude body1="gripper_left_finger_link" body2="fruit_4"/>
  </contact>

  <keyframe>
    <!-- robot home (torso 0.15; arm 0.20 -1.34 -0.20 1.94 -1.57 1.37 0; fingers 0.02), then
         every free object at its home pose (pos, quat w x y z) -->
    <key name="home"
         qpos="0.15 0.2 -1.34 -0.2 1.94 -1.57 1.37 0 0.02 0.02
              0.6 -0.32 0.78 1 0 0 0
              0.63 -0.18 0.86 1 0 0 0
              0.58 -0.36 0.96 1 0 0 0
              0.64 -0.26 1.04 1 0 0 0
              0.6 -0.12 0.72 1 0 0 0"
         ctrl="0.15 0.2 -1.34 -0.2 1.94 -1.57 1.37 0 0.02 0.02"/>
  </keyframe>
</mujoco>
