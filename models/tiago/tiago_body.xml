<!--
  furrow Tiago robot (single arm, right), includable part.

  PAL TIAGo: pmb2 base (fixed to the world: world frame = base_footprint), lifting torso,
  7-DoF right arm with wrist-2017, Schunk FT sensor and PAL parallel gripper. All numbers are
  from PAL's URDF as collected in shared/notes/tiago.md (sections 1-4); collision geometry is
  primitives only (boxes and cylinders from the hull fits of tiago.md 4.2/4.3).

  This file is meant to be included by a top-level model with <include file="..."/>; it holds
  the compiler/option/visual settings the robot needs, default classes, the robot body tree,
  the contact excludes and the position servos. The including file adds the floor, lights,
  cameras, task objects and a "home" keyframe (a keyframe must list the whole qpos, so it
  cannot live here). Models that include it: ../tiago/tiago.xml and ../scenes/*.xml.

  qpos order (nq = 10 for the robot alone, always first):
    torso_lift_joint, arm_1_joint .. arm_7_joint, gripper_right_finger_joint,
    gripper_left_finger_joint.
  Actuators: one <general> position servo per joint, in the same order, named <joint>_servo
  without the "_joint" suffix (torso_lift_servo, arm_1_servo, ..., gripper_left_finger_servo).

  Fixed links of the URDF are merged: base_footprint = world, torso_fixed_column_link's box is
  a geom of torso_fixed_link, arm_tool_link / wrist_ft_link / wrist_ft_tool_link are merged into
  arm_7_link (their 0.3 kg with the FT cylinder; fused inertial from tiago.md section 3), and
  gripper_link is a body without joint under arm_7_link. arm_tool_link and
  gripper_grasping_frame are sites whose frames equal the URDF frames.
-->
<mujoco model="tiago_body">
  <compiler angle="radian" autolimits="false"/>
  <option timestep="0.004" integrator="Euler"/>
  <size nconmax="200" njmax="600"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="2048"/>
  </visual>

  <default>
    <default class="tiago">
      <geom contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001"
            rgba="0.85 0.85 0.85 1"/>
      <default class="tiago_dark">
        <geom rgba="0.22 0.22 0.24 1"/>
      </default>
      <default class="tiago_gripper">
        <geom rgba="0.12 0.12 0.12 1"/>
      </default>
      <default class="tiago_arm_big">
        <!-- arm_1..4: PAL effort 43/43/26/26 N m; damping 10 (Menagerie; PAL humble says 40,
             kinetic 1); armature = reflected rotor inertia (assumed, not from PAL) -->
        <joint type="hinge" axis="0 0 1" limited="true" damping="10" armature="0.1"/>
      </default>
      <default class="tiago_arm_wrist">
        <joint type="hinge" axis="0 0 1" limited="true" damping="1" armature="0.02"/>
      </default>
      <default class="tiago_finger">
        <joint type="slide" limited="true" range="0 0.045" damping="80" armature="0.01"/>
        <geom friction="1.5 0.005 0.0001" rgba="0.12 0.12 0.12 1"/>
      </default>
      <site type="sphere" size="0.008" rgba="1 0.2 0.2 1" group="4"/>
    </default>
  </default>

  <worldbody>
    <!-- base_footprint = world; base_footprint_joint (fixed) -> base_link -->
    <body name="base_link" childclass="tiago" pos="0 0 0.0985">
      <inertial pos="-1.06e-6 1.09e-6 3.87e-5" mass="28.26649"
                fullinertia="0.465408937 0.483193291 0.550939703 0.002160024 -0.001760255 -0.000655952"/>
      <!-- pmb2 base: cylinder r 0.265, z -0.076 .. 0.198 in base_link -->
      <geom name="base_link_body" class="tiago_dark" type="cylinder" size="0.265 0.137"
            pos="0 0 0.061"/>

      <body name="torso_fixed_link" pos="-0.062 0 0.193">
        <inertial pos="0.02435 -0.00464 0.159" mass="14.0136"
                  fullinertia="0.383411 0.405773 0.076998 0.000364 -0.024389 -0.000782"/>
        <geom name="torso_fixed_plate" type="box" size="0.2 0.125 0.02" pos="0.085 0 0.02"/>
        <geom name="torso_fixed_block" type="box" size="0.125 0.125 0.05" pos="0 0 0.05"/>
        <!-- torso_fixed_column_link (at base_link (-0.062, 0, 0.195)): the visual box
             0.18 x 0.20 x 0.55, since the URDF collision box 0.23 x 0.23 hits arm_1 -->
        <geom name="torso_fixed_column" class="tiago_dark" type="box" size="0.09 0.1 0.275"
              pos="0 0 0.277"/>

        <body name="torso_lift_link" pos="0 0 0.597">
          <inertial pos="0.04361 -0.00116 -0.17334" mass="6.93198"
                    fullinertia="0.24487 0.249269 0.090395 -0.001456 -0.009742 0.008281"/>
          <joint name="torso_lift_joint" type="slide" axis="0 0 1" limited="true"
                 range="0 0.35" damping="1000" armature="1"/>
          <geom name="torso_lift_core" type="box" size="0.1402 0.1673 0.0688" pos="-0.0229 0.0000 -0.0685"/>
          <geom name="torso_lift_core_b" type="box" size="0.1158 0.1254 0.1783" pos="0.0006 0.0000 -0.2889"/>
          <geom name="torso_lift_core_c" type="box" size="0.1297 0.1661 0.0417" pos="-0.0333 0.0017 -0.1774"/>
          <geom name="torso_lift_shoulder" type="cylinder" size="0.0552" fromto="0.1541 0.0151 -0.2590 0.1541 0.0136 -0.1644"/>
          <geom name="torso_lift_neck" class="tiago_dark" type="box" size="0.0667 0.0657 0.0358" pos="0.1731 -0.0001 -0.0356"/>
          <geom name="torso_lift_neck_b" class="tiago_dark" type="box" size="0.0700 0.0657 0.0269" pos="0.1540 -0.0001 -0.0757" quat="0.977416 0 -0.211325 0"/>
          <!-- The torso, neck and head (head_1_link / head_2_link at zero pan and tilt, as fixed
               geoms: no head joints in furrow's model) are unions of primitives fitted to PAL's
               collision hulls (tiago_robot's .dae files, in this body's frame): each contains
               every hull vertex with 0.2 mm to spare and sits 0.5-11 mm from the hull on
               average, where tiago.md 4.2's bounding boxes sat 6-20 mm off (the arm grazed
               their corners where the real robot has air; models/tiago/README.md) -->
          <geom name="head_1" class="tiago_dark" type="cylinder" size="0.0812" fromto="0.1929 -0.0432 0.0969 0.1929 0.0432 0.0969"/>
          <geom name="head_1_b" class="tiago_dark" type="box" size="0.0525 0.0432 0.0236" pos="0.1788 0.0000 0.0274"/>
          <geom name="head_2" type="cylinder" size="0.0729" fromto="0.1027 -0.0575 0.1525 0.2953 -0.0575 0.1525"/>
          <geom name="head_2_b" type="cylinder" size="0.0729" fromto="0.1027 0.0575 0.1525 0.2953 0.0575 0.1525"/>
          <geom name="head_2_c" type="box" size="0.0908 0.0678 0.0869" pos="0.2045 0 0.1364"/>

          <body name="arm_1_link" pos="0.15505 0.014 -0.151" quat="0.70710678 0 0 -0.70710678">
            <!-- PAL tensor 0.002471 0.006132 0.006704 -0.001809 -0.001202 0.000494 violates
                 A + B >= C (principal 0.001557 0.005976 0.007774). Corrected: same principal
                 axes and largest moment, the two smaller moments each raised by
                 (C - A - B)/2 + 0.0005 C, giving principal 0.0016811 0.0061006 0.0077739 -->
            <inertial pos="0.061191 -0.022397 -0.012835" mass="1.563428"
                      fullinertia="0.00257849825 0.00620928238 0.00676787125 -0.001780864 -0.00117010466 0.000440670798"/>
            <joint name="arm_1_joint" class="tiago_arm_big" range="0 2.748893572"/>
            <geom name="arm_1_hub" type="cylinder" size="0.052 0.046" pos="0 0 -0.0075"/>
            <geom name="arm_1_beam" class="tiago_dark" type="box" size="0.0625 0.035 0.035"
                  pos="0.0625 0.018 -0.031"/>
            <geom name="arm_1_housing" type="cylinder" size="0.052"
                  fromto="0.125 -0.0515 -0.031 0.125 0.0875 -0.031"/>

            <body name="arm_2_link" pos="0.125 0.0195 -0.031" quat="0.70710678 0.70710678 0 0">
              <inertial pos="0.030432 0.000229 -0.005942" mass="1.800397"
                        fullinertia="0.001809 0.004333 0.004341 0.000015 0.000254 0.000014"/>
              <joint name="arm_2_joint" class="tiago_arm_big" range="-1.570796327 1.090830782"/>
              <geom name="arm_2_hub" type="cylinder" size="0.052 0.052" pos="0 0 0.005"/>
              <geom name="arm_2_stub" class="tiago_dark" type="cylinder" size="0.05"
                    fromto="0.045 0 -0.0015 0.0815 0 -0.0015"/>

              <body name="arm_3_link" pos="0.0895 0 -0.0015" quat="0.5 -0.5 -0.5 0.5">
                <inertial pos="0.007418 -0.004361 -0.134194" mass="1.8"
                          fullinertia="0.019541 0.019936 0.002864 -0.000105 -0.001717 0.000852"/>
                <joint name="arm_3_joint" class="tiago_arm_big" range="-3.534291735 1.570796327"/>
                <geom name="arm_3_tube" type="cylinder" size="0.05" fromto="0 0 0.009 0 0 -0.17"/>
                <geom name="arm_3_elbow" class="tiago_dark" type="cylinder" size="0.056"
                      fromto="-0.02 -0.046 -0.222 -0.02 0.058 -0.222"/>

                <body name="arm_4_link" pos="-0.02 -0.027 -0.222" quat="0.5 -0.5 -0.5 -0.5">
                  <inertial pos="-0.095658 0.014666 0.018133" mass="1.432697"
                            fullinertia="0.00204 0.008424 0.008686 0.000725 -0.00115 -0.000204"/>
                  <joint name="arm_4_joint" class="tiago_arm_big" range="-0.392699082 2.35619449"/>
                  <geom name="arm_4_hub" type="cylinder" size="0.055 0.053" pos="0 0 0.021"/>
                  <geom name="arm_4_forearm" type="cylinder" size="0.05"
                        fromto="-0.05 0.02 0.027 -0.19 0.02 0.027"/>

                  <body name="arm_5_link" pos="-0.162 0.02 0.027"
                        quat="0.70710678 0 -0.70710678 0">
                    <inertial pos="0.001078 -0.000151 -0.077173" mass="0.9359143689"
                              fullinertia="0.001036187977 0.000794527176 0.00043983123 1.0622321e-7 1.9920336e-6 -2.56396107e-7"/>
                    <joint name="arm_5_joint" class="tiago_arm_wrist" range="-2.094395102 2.094395102"/>
                    <geom name="arm_5_tube" type="cylinder" size="0.05" fromto="0 0 -0.012 0 0 0.1"/>
                    <geom name="arm_5_wrist" class="tiago_dark" type="cylinder" size="0.05"
                          fromto="0 -0.06 0.15 0 0.06 0.15"/>

                    <body name="arm_6_link" pos="0 0 0.15" quat="0.5 -0.5 -0.5 -0.5">
                      <inertial pos="-0.000153 -0.003122 0.000183" mass="0.30275767222"
                                fullinertia="3.29233557e-5 3.8533441e-5 3.33282849e-5 6.31537395e-8 -4.567e-11 -2.01613083e-7"/>
                      <joint name="arm_6_joint" class="tiago_arm_wrist" range="-1.413716694 1.413716694"/>
                      <geom name="arm_6_box" class="tiago_dark" type="box"
                            size="0.0547 0.0421 0.0208" pos="0.0135 0 0"/>

                      <body name="arm_7_link" pos="0 0 0" quat="0.5 0.5 0.5 0.5">
                        <!-- arm_7 (wrist-2017) + arm_tool + wrist_ft + wrist_ft_tool fused
                             (tiago.md section 3) -->
                        <inertial pos="2.5e-6 -7.5e-7 0.039663" mass="0.4"
                                  fullinertia="3.33091e-4 3.32955e-4 2.01899e-5 -1.39e-7 5.34e-8 -3.21e-8"/>
                        <joint name="arm_7_joint" class="tiago_arm_wrist" range="-2.094395102 2.094395102"/>
                        <!-- FT sensor + tool flange, arm_7 z 0.046 .. 0.0715 -->
                        <geom name="wrist_ft" class="tiago_dark" type="cylinder" size="0.025"
                              fromto="0 0 0.03 0 0 0.0715"/>
                        <site name="arm_tool_link" pos="0 0 0.046" quat="0.5 -0.5 -0.5 -0.5"/>

                        <!-- gripper_link: arm_tool -> wrist_ft -> wrist_ft_tool -> gripper_link
                             composed: (0, 0, 0.076575), quat (0, 1, -1, 0)/sqrt(2) -->
                        <body name="gripper_link" pos="0 0 0.076575"
                              quat="0 0.7071067812 -0.7071067812 0">
                          <inertial pos="-0.000294 0.000291 -0.033086" mass="0.60266"
                                    fullinertia="0.000693 0.001024 0.000672 0.000045 0 0"/>
                          <geom name="gripper_body" class="tiago_gripper" type="box"
                                size="0.0516 0.039 0.0581" pos="0 0 -0.0399"/>
                          <!-- gripper_grasping_frame_joint: xyz (0 0 -0.12),
                               rpy (-1.5708 1.5708 0) exactly as PAL writes it -->
                          <site name="gripper_grasping_frame" pos="0 0 -0.12"
                                quat="0.4999981634 -0.5 0.5 0.5000018366"/>

                          <!-- finger tensor 0.000232 0.000224 0.000029 -0.000005 -0.000032
                               0.000036 violates A + B >= C; corrected as for arm_1 -->
                          <body name="gripper_right_finger_link">
                            <inertial pos="-0.00447 0.010766 -0.121013" mass="0.10998"
                                      fullinertia="0.000232711309 0.00022527128 3.08097204e-5 -4.13954658e-6 -3.16799828e-5 3.57675985e-5"/>
                            <joint name="gripper_right_finger_joint" class="tiago_finger" axis="1 0 0"/>
                            <geom name="gripper_right_finger" class="tiago_finger" type="box"
                                  size="0.005 0.025 0.055" pos="0.005 0 -0.165"/>
                          </body>
                          <body name="gripper_left_finger_link">
                            <inertial pos="-0.00447 0.010766 -0.121013" mass="0.10998"
                                      fullinertia="0.000232711309 0.00022527128 3.08097204e-5 -4.13954658e-6 -3.16799828e-5 3.57675985e-5"/>
                            <joint name="gripper_left_finger_joint" class="tiago_finger" axis="-1 0 0"/>
                            <geom name="gripper_left_finger" class="tiago_finger" type="box"
                                  size="0.005 0.025 0.055" pos="-0.005 0 -0.165"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <!-- parent-child filtering does not apply below a static (world-welded) body -->
    <exclude body1="base_link" body2="torso_lift_link"/>
    <exclude body1="torso_fixed_link" body2="torso_lift_link"/>
    <!-- structural overlaps between links that are not parent and child -->
    <exclude body1="torso_lift_link" body2="arm_2_link"/>
    <exclude body1="arm_1_link" body2="arm_3_link"/>
    <exclude body1="arm_3_link" body2="arm_5_link"/>
    <exclude body1="arm_4_link" body2="arm_6_link"/>
    <exclude body1="arm_5_link" body2="arm_7_link"/>
    <exclude body1="arm_5_link" body2="gripper_link"/>
    <exclude body1="arm_6_link" body2="gripper_link"/>
    <exclude body1="gripper_left_finger_link" body2="gripper_right_finger_link"/>
    <!-- pairs MuJoCo's own filter always rejects (both welded to the world, or parent and child
         by weld); excluded, the broadphase skips them instead of testing each of their geom pairs,
         every step. scenes_test checks that no such pair is left out. -->
    <exclude body1="world" body2="base_link"/>
    <exclude body1="world" body2="torso_fixed_link"/>
    <exclude body1="base_link" body2="torso_fixed_link"/>
    <exclude body1="torso_lift_link" body2="arm_1_link"/>
    <exclude body1="arm_1_link" body2="arm_2_link"/>
    <exclude body1="arm_2_link" body2="arm_3_link"/>
    <exclude body1="arm_3_link" body2="arm_4_link"/>
    <exclude body1="arm_4_link" body2="arm_5_link"/>
    <exclude body1="arm_5_link" body2="arm_6_link"/>
    <exclude body1="arm_6_link" body2="arm_7_link"/>
    <exclude body1="arm_7_link" body2="gripper_link"/>
    <exclude body1="arm_7_link" body2="gripper_right_finger_link"/>
    <exclude body1="arm_7_link" body2="gripper_left_finger_link"/>
    <exclude body1="gripper_link" body2="gripper_right_finger_link"/>
    <exclude body1="gripper_link" body2="gripper_left_finger_link"/>
  </contact>

  <!-- Position servos: force = kp (ctrl - q) - kv qdot, clamped to PAL's effort. 2.2.2 has no
       position kv, hence <general>. Gravity is not the servo's job: the executor adds
       qfrc_applied = qfrc_bias. Tracking lag of a ramp is (kv + damping) qdot / kp; the
       executor may feed (kv + damping) qdot_des forward through qfrc_applied.
       Reasoning for kp/kv: models/tiago/README.md. -->
  <actuator>
    <general name="torso_lift_servo" joint="torso_lift_joint" gainprm="50000" biastype="affine"
             biasprm="0 -50000 -1000" ctrllimited="true" ctrlrange="0 0.35"
             forcelimited="true" forcerange="-2000 2000"/>
    <general name="arm_1_servo" joint="arm_1_joint" gainprm="1000" biastype="affine"
             biasprm="0 -1000 -20" ctrllimited="true" ctrlrange="0 2.748893572"
             forcelimited="true" forcerange="-43 43"/>
    <general name="arm_2_servo" joint="arm_2_joint" gainprm="1000" biastype="affine"
             biasprm="0 -1000 -20" ctrllimited="true" ctrlrange="-1.570796327 1.090830782"
             forcelimited="true" forcerange="-43 43"/>
    <general name="arm_3_servo" joint="arm_3_joint" gainprm="600" biastype="affine"
             biasprm="0 -600 -10" ctrllimited="true" ctrlrange="-3.534291735 1.570796327"
             forcelimited="true" forcerange="-26 26"/>
    <general name="arm_4_servo" joint="arm_4_joint" gainprm="600" biastype="affine"
             biasprm="0 -600 -10" ctrllimited="true" ctrlrange="-0.392699082 2.35619449"
             forcelimited="true" forcerange="-26 26"/>
    <general name="arm_5_servo" joint="arm_5_joint" gainprm="100" biastype="affine"
             biasprm="0 -100 -2" ctrllimited="true" ctrlrange="-2.094395102 2.094395102"
             forcelimited="true" forcerange="-3 3"/>
    <general name="arm_6_servo" joint="arm_6_joint" gainprm="100" biastype="affine"
             biasprm="0 -100 -2" ctrllimited="true" ctrlrange="-1.413716694 1.413716694"
             forcelimited="true" forcerange="-6.6 6.6"/>
    <general name="arm_7_servo" joint="arm_7_joint" gainprm="100" biastype="affine"
             biasprm="0 -100 -2" ctrllimited="true" ctrlrange="-2.094395102 2.094395102"
             forcelimited="true" forcerange="-6.6 6.6"/>
    <general name="gripper_right_finger_servo" joint="gripper_right_finger_joint"
             gainprm="1000" biastype="affine" biasprm="0 -1000 -10" ctrllimited="true"
             ctrlrange="0 0.045" forcelimited="true" forcerange="-16 16"/>
    <general name="gripper_left_finger_servo" joint="gripper_left_finger_joint"
             gainprm="1000" biastype="affine" biasprm="0 -1000 -10" ctrllimited="true"
             ctrlrange="0 0.045" forcelimited="true" forcerange="-16 16"/>
  </actuator>
</mujoco>
