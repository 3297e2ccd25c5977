<!--
  furrow scene: session 3: tomato plant with stems, leaves and five fruits in 3-D, a crate.
  Geometry table and reachability check: README.md in this folder.
  The robot comes from ../tiago/tiago_body.xml (base_footprint = world, fixed base). qpos: the
  robot (10 values), then the side stems' hinges (side_stem_0_pitch, side_stem_0_yaw, ...,
  side_stem_4_yaw: 10 values), then the free objects in the order listed below.
  Free objects: fruit_0 .. fruit_4 (held at their anchors fruit_N_anchor by the executor until
  detached, see README.md). Fixed base: plant (pot, stake, main stem, leaves, and the side stems
  on sprung hinges: bodies with joints, part of the scene, never free objects), crate.
  The fruits stand around the lab's fruit plane (x 0.68, models/tasks/harvesting.yaml) inside its
  y/z span, so that the lab's demonstrations generalise to them; the plant stands behind them
  (main stem at x 0.86), its side stems run back from above each fruit, clear of the hand's path.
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
      <!-- Side stems bend: each is a body on a sprung universal joint at the main stem (pitch
           about the horizontal axis across the stem, positive lifts it; yaw about the vertical).
           Stiffness: a green tomato side stem (the truss peduncle) is ~8 mm thick (capsule
           r 0.004) and here 0.11-0.24 m long to the knuckle (L ~ 0.2 m). Fresh herbaceous stem
           tissue has E of some tens of MPa (50 MPa taken), so EI = E pi d^4 / 64 = 0.010 N m^2,
           and the hinge that gives a cantilever's tip deflection under a tip load, k = 3 EI / L,
           is 0.15 N m/rad (one value for every stem, so that every fruit is alike): a hand
           brushing the stem 0.15 m out feels 0.1 N per 0.1 rad of bend, a hundredth of the
           contact rule's 10 N (sim/contacts.h kCollisionForce).
           Damping 0.002 N m s/rad: 0.15-0.35 of critical for the stems' 0.5-3.5e-4 kg m^2 about
           their base (3-9 Hz; a plant sways a few times after a push).
           Range +-0.3 rad (17 degrees, a 3-7 cm swing at the knuckle): the bend a hand may give a
           truss in passing. Bent further, the hand is levering the truss about its junction with
           the main stem, where trusses kink and tear (growers fit truss supports against just
           that); this bound is a judgement, not a measured failure bend. The model stops there
           with a stiff joint limit (solreflimit 0.008 s, two steps; solimplimit 0.99-0.999), so a
           hand that pushes a stem past its bend meets a hard stop and its contact force climbs
           past 10 N: a collision, as damaging the plant is.
           Contact: solimp 0.99-0.999, and solmix 1000 so that these win over the robot's
           defaults. MuJoCo scales a soft contact's force with the lighter body's effective mass:
           with the default solimp (0.9-0.95) a finger went through a 10 g stem at its stop at
           under 2 N (4 mm deep, the stem's radius); hardened, the stem at its stop holds the hand
           as the fixed main stem does (20 N at 1.5 mm).
           springref: the bend that carries the stem's own weight (7-14 g at density 1000), so that
           the drawn pose (qpos 0 in the home keyframe) is at rest. The fruit's weight is not on
           the stem: the executor's virtual stem holds each fruit at fruit_N_anchor until it is
           pulled off (sim/src/held_objects.h). -->
      <default class="side_stem">
        <joint type="hinge" limited="true" range="-0.3 0.3" stiffness="0.15" damping="0.002"
               solreflimit="0.008 1" solimplimit="0.99 0.999 0.001"/>
        <geom type="capsule" size="0.004" rgba="0.3 0.6 0.2 1" solimp="0.99 0.999 0.001" solmix="1000"/>
      </default>
      <!-- pedicels are drawn only: the virtual stem at fruit_N_anchor holds and releases the fruit -->
      <default class="pedicel">
        <geom type="capsule" size="0.0025" contype="0" conaffinity="0" rgba="0.3 0.6 0.2 1"/>
      </default>
      <!-- Leaves yield: visual only. A tomato leaf is compound: leaflets of a 0.2-0.3 mm lamina on
           1-2 mm petiolules along a 3-5 mm rachis 0.3-0.5 m long. As a cantilever (E ~ 50 MPa,
           d 4 mm, L 0.3 m) the rachis has a tip stiffness 3 EI / L^3 ~ 0.07 N/m and a leaflet far
           less: to push back on a hand with the contact rule's 10 N a leaf would have to bend by
           metres, and it folds aside or tears long before. A leaf can never be a collision, so it
           takes no part in contacts (contype = conaffinity = 0); it is drawn, and hides what it
           hides from the cameras. -->
      <default class="leaf">
        <geom type="ellipsoid" size="0.07 0.035 0.003" contype="0" conaffinity="0" rgba="0.25 0.6 0.2 1"/>
      </default>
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
    <!-- tomato plant in a pot (fixed base): a main stem tied to a stake, five side stems that
         bend (sprung hinges, class side_stem), each ending in a pedicel and its fruit, and
         leaves that yield (visual only, class leaf). Reasons in the default classes above. -->
    <body name="plant" pos="0.86 -0.25 0">
      <geom name="pot" type="cylinder" size="0.12 0.13" pos="0 0 0.13" rgba="0.6 0.3 0.15 1"/>
      <geom name="pot_soil" class="soil" type="cylinder" size="0.11 0.005" pos="0 0 0.26"/>
      <geom name="stake" class="wood" type="cylinder" size="0.008 0.5" pos="0.03 0.03 0.75"/>
      <geom name="main_stem" class="plant" type="capsule" size="0.012" fromto="0 0 0.26 0 0 1.15"/>
      <body name="side_stem_0" pos="0 0 0.815">
        <joint name="side_stem_0_pitch" class="side_stem" axis="-0.5755 0.8178 0" springref="0.0498"/>
        <joint name="side_stem_0_yaw" class="side_stem" axis="0 0 1"/>
        <geom name="side_stem_0" class="side_stem" fromto="-0.01308 -0.009208 -0.004887 -0.08033 -0.05653 -0.03"/>
        <geom name="side_stem_0_end" class="side_stem" fromto="-0.08033 -0.05653 -0.03 -0.1256 -0.03538 -0.03"/>
        <geom name="pedicel_0" class="pedicel" fromto="-0.1256 -0.03538 -0.03 -0.18 -0.01 -0.06"/>
      </body>
      <site name="fruit_0_anchor" pos="-0.18 -0.01 0.72" size="0.008" group="4"/>
      <body name="side_stem_1" pos="0 0 0.855">
        <joint name="side_stem_1_pitch" class="side_stem" axis="0.7478 0.6639 0" springref="0.0817"/>
        <joint name="side_stem_1_yaw" class="side_stem" axis="0 0 1"/>
        <geom name="side_stem_1" class="side_stem" fromto="-0.01062 0.01197 -0.003428 -0.09295 0.1047 -0.03"/>
        <geom name="side_stem_1_end" class="side_stem" fromto="-0.09295 0.1047 -0.03 -0.1416 0.1162 -0.03"/>
        <geom name="pedicel_1" class="pedicel" fromto="-0.1416 0.1162 -0.03 -0.2 0.13 -0.06"/>
      </body>
      <site name="fruit_1_anchor" pos="-0.2 0.13 0.76" size="0.008" group="4"/>
      <body name="side_stem_2" pos="0 0 0.975">
        <joint name="side_stem_2_pitch" class="side_stem" axis="-0.9419 0.336 0" springref="0.1212"/>
        <joint name="side_stem_2_yaw" class="side_stem" axis="0 0 1"/>
        <geom name="side_stem_2" class="side_stem" fromto="-0.005375 -0.01507 -0.002381 -0.06774 -0.1899 -0.03"/>
        <geom name="side_stem_2_end" class="side_stem" fromto="-0.06774 -0.1899 -0.03 -0.1097 -0.1627 -0.03"/>
        <geom name="pedicel_2" class="pedicel" fromto="-0.1097 -0.1627 -0.03 -0.16 -0.13 -0.06"/>
      </body>
      <site name="fruit_2_anchor" pos="-0.16 -0.13 0.88" size="0.008" group="4"/>
      <body name="side_stem_3" pos="0 0 1.055">
        <joint name="side_stem_3_pitch" class="side_stem" axis="0.7445 0.6676 0" springref="0.0612"/>
        <joint name="side_stem_3_yaw" class="side_stem" axis="0 0 1"/>
        <geom name="side_stem_3" class="side_stem" fromto="-0.01068 0.01191 -0.004354 -0.0736 0.08208 -0.03"/>
        <geom name="side_stem_3_end" class="side_stem" fromto="-0.0736 0.08208 -0.03 -0.122 0.09477 -0.03"/>
        <geom name="pedicel_3" class="pedicel" fromto="-0.122 0.09477 -0.03 -0.18 0.11 -0.06"/>
      </body>
      <site name="fruit_3_anchor" pos="-0.18 0.11 0.96" size="0.008" group="4"/>
      <body name="side_stem_4" pos="0 0 1.075">
        <joint name="side_stem_4_pitch" class="side_stem" axis="-0.7875 0.6163 0" springref="0.0468"/>
        <joint name="side_stem_4_yaw" class="side_stem" axis="0 0 1"/>
        <geom name="side_stem_4" class="side_stem" fromto="-0.009861 -0.0126 -0.004849 -0.061 -0.07795 -0.03"/>
        <geom name="side_stem_4_end" class="side_stem" fromto="-0.061 -0.07795 -0.03 -0.106 -0.05616 -0.03"/>
        <geom name="pedicel_4" class="pedicel" fromto="-0.106 -0.05616 -0.03 -0.16 -0.03 -0.06"/>
      </body>
      <site name="fruit_4_anchor" pos="-0.16 -0.03 0.98" size="0.008" group="4"/>
      <geom name="leaf_0" class="leaf" pos="0.06 0.1 0.45" euler="0.25 0 1"/>
      <geom name="leaf_1" class="leaf" pos="0.08 -0.09 0.55" euler="0.25 0 -0.9"/>
      <geom name="leaf_2" class="leaf" pos="0.09 0.06 0.68" euler="-0.2 0 0.5"/>
      <geom name="leaf_3" class="leaf" pos="0.07 -0.08 0.8" euler="0.2 0 -0.8"/>
      <geom name="leaf_4" class="leaf" pos="0.09 0.08 0.93" euler="-0.2 0 0.7"/>
      <geom name="leaf_5" class="leaf" pos="0.06 -0.1 1.02" euler="0.2 0 -1.1"/>
      <geom name="leaf_6" class="leaf" pos="0.05 0.05 1.12" euler="0.3 0 0.8"/>
      <!-- leaf_7 hangs 6 cm in front of fruit_0, across the hand's approach (radial from
           the shoulder): the fingers pass through it at every grasp of fruit_0
           (tests/sim/plant_test.cc) -->
      <geom name="leaf_7_petiole" class="leaf" type="capsule" size="0.002" fromto="0 0 0.79 -0.2344 0.01538 0.75"/>
      <geom name="leaf_7" class="leaf" pos="-0.2344 0.01538 0.72" xyaxes="0.423 0.9061 0 0 0 1"/>
    </body>
    <!-- the five fruits, all alike: r 0.035, 0.1 kg, home = anchor. Each hangs from its pedicel's
         knuckle, 6.5 cm above and 6 cm behind its centre (behind: along the hand's approach,
         radial from the shoulder), and its side stem runs on straight back along the approach
         for 5 cm before it turns to the main stem: every fruit meets the hand alike, the stem
         above and beyond the open fingers. -->
    <body name="fruit_0" pos="0.68 -0.26 0.72">
      <freejoint name="fruit_0_free"/>
      <geom name="fruit_0" type="sphere" size="0.035" mass="0.1" rgba="0.85 0.12 0.08 1"/>
    </body>
    <body name="fruit_1" pos="0.66 -0.12 0.76">
      <freejoint name="fruit_1_free"/>
      <geom name="fruit_1" type="sphere" size="0.035" mass="0.1" rgba="0.85 0.12 0.08 1"/>
    </body>
    <body name="fruit_2" pos="0.7 -0.38 0.88">
      <freejoint name="fruit_2_free"/>
      <geom name="fruit_2" type="sphere" size="0.035" mass="0.1" rgba="0.85 0.12 0.08 1"/>
    </body>
    <body name="fruit_3" pos="0.68 -0.14 0.96">
      <freejoint name="fruit_3_free"/>
      <geom name="fruit_3" type="sphere" size="0.035" mass="0.1" rgba="0.85 0.12 0.08 1"/>
    </body>
    <body name="fruit_4" pos="0.7 -0.28 0.98">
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
    <!-- a side stem grows out of the main stem: its base inside the main stem is no contact
         (the plant body is welded to the world, so MuJoCo's parent filter does not apply) -->
    <exclude body1="plant" body2="side_stem_0"/>
    <exclude body1="plant" body2="side_stem_1"/>
    <exclude body1="plant" body2="side_stem_2"/>
    <exclude body1="plant" body2="side_stem_3"/>
    <exclude body1="plant" body2="side_stem_4"/>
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
    <!-- pairs MuJoCo's filter always rejects (both welded to the world): excluded, they cost
         the broadphase nothing (models/scenes/README.md, What collides) -->
    <exclude body1="world" body2="plant"/>
    <exclude body1="world" body2="crate"/>
    <exclude body1="base_link" body2="plant"/>
    <exclude body1="base_link" body2="crate"/>
    <exclude body1="torso_fixed_link" body2="plant"/>
    <exclude body1="torso_fixed_link" body2="crate"/>
    <exclude body1="plant" body2="crate"/>
  </contact>

  <keyframe>
    <!-- robot home (torso 0.15; arm 0.20 -1.34 -0.20 1.94 -1.57 1.37 0; fingers 0.02), the side
         stems as drawn (pitch, yaw of side_stem_0 .. 4: 0, their springref carries their weight),
         then every free object at its home pose (pos, quat w x y z) -->
    <key name="home"
         qpos="0.15 0.2 -1.34 -0.2 1.94 -1.57 1.37 0 0.02 0.02
              0 0 0 0 0 0 0 0 0 0
              0.68 -0.26 0.72 1 0 0 0
              0.66 -0.12 0.76 1 0 0 0
              0.7 -0.38 0.88 1 0 0 0
              0.68 -0.14 0.96 1 0 0 0
              0.7 -0.28 0.98 1 0 0 0"
         ctrl="0.15 0.2 -1.34 -0.2 1.94 -1.57 1.37 0 0.02 0.02"/>
  </keyframe>
</mujoco>
