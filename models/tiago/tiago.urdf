<?xml version="1.0"?>
<!--
  furrow Tiago URDF: single-arm PAL TIAGo, right arm, wrist-2017, Schunk FT sensor, PAL
  gripper. Numbers copied from shared/notes/tiago.md sections 1-4 (PAL tiago_robot humble-devel
  xacro, hand-expanded for reflect=1, tiago_dual=-1, no_safety_eps=False, arm_N_offset=0).
  Collision geometry: boxes and cylinders only (tiago.md 4.1-4.3), identical to
  tiago_body.xml. The pmb2 base is fixed: base_footprint is the world frame.
  Inertia corrections (PAL's arm_1 and finger tensors violate A + B >= C): see the comments at
  those links and models/tiago/README.md.
  Head links are not modelled as links; their boxes are collision geoms of torso_lift_link
  (zero pan/tilt), as in the MJCF.
-->
<robot name="tiago">
  <link name="base_footprint"/>

  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.0985" rpy="0 0 0"/>
  </joint>

  <link name="base_link">
    <inertial>
      <origin xyz="-1.06e-6 1.09e-6 3.87e-5" rpy="0 0 0"/>
      <mass value="28.26649"/>
      <inertia ixx="0.465408937" iyy="0.483193291" izz="0.550939703"
               ixy="0.002160024" ixz="-0.001760255" iyz="-0.000655952"/>
    </inertial>
    <collision name="base_link_body">
      <origin xyz="0 0 0.061" rpy="0 0 0"/>
      <geometry><cylinder radius="0.265" length="0.274"/></geometry>
    </collision>
  </link>

  <joint name="torso_fixed_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_fixed_link"/>
    <origin xyz="-0.062 0 0.193" rpy="0 0 0"/>
  </joint>

  <link name="torso_fixed_link">
    <inertial>
      <origin xyz="0.02435 -0.00464 0.159" rpy="0 0 0"/>
      <mass value="14.0136"/>
      <inertia ixx="0.383411" iyy="0.405773" izz="0.076998"
               ixy="0.000364" ixz="-0.024389" iyz="-0.000782"/>
    </inertial>
    <collision name="torso_fixed_plate">
      <origin xyz="0.085 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.4 0.25 0.04"/></geometry>
    </collision>
    <collision name="torso_fixed_block">
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.25 0.25 0.1"/></geometry>
    </collision>
    <!-- torso_fixed_column_link box (visual size 0.18 x 0.20 x 0.55, see tiago.md 4.4) -->
    <collision name="torso_fixed_column">
      <origin xyz="0 0 0.277" rpy="0 0 0"/>
      <geometry><box size="0.18 0.2 0.55"/></geometry>
    </collision>
  </link>

  <joint name="torso_lift_joint" type="prismatic">
    <parent link="torso_fixed_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="0 0 0.597" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.35" effort="2000" velocity="0.07"/>
    <dynamics damping="1000"/>
  </joint>

  <link name="torso_lift_link">
    <inertial>
      <origin xyz="0.04361 -0.00116 -0.17334" rpy="0 0 0"/>
      <mass value="6.93198"/>
      <inertia ixx="0.24487" iyy="0.249269" izz="0.090395"
               ixy="-0.001456" ixz="-0.009742" iyz="0.008281"/>
    </inertial>
    <collision name="torso_lift_core">
      <origin xyz="-0.0229 0.0003 -0.2335" rpy="0 0 0"/>
      <geometry><box size="0.2798 0.3346 0.467"/></geometry>
    </collision>
    <collision name="torso_lift_shoulder">
      <origin xyz="0.1541 0.0143 -0.2117" rpy="0 0 0"/>
      <geometry><box size="0.1096 0.1112 0.095"/></geometry>
    </collision>
    <collision name="torso_lift_neck">
      <origin xyz="0.1595 0 -0.0608" rpy="0 0 0"/>
      <geometry><box size="0.16 0.1308 0.1216"/></geometry>
    </collision>
    <collision name="head_1">
      <origin xyz="0.192 0 0.0885" rpy="0 0 0"/>
      <geometry><box size="0.1598 0.086 0.169"/></geometry>
    </collision>
    <collision name="head_2">
      <origin xyz="0.199 0 0.1364" rpy="0 0 0"/>
      <geometry><box size="0.192 0.2598 0.1732"/></geometry>
    </collision>
  </link>

  <joint name="arm_1_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="arm_1_link"/>
    <origin xyz="0.15505 0.014 -0.151" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.748893572" effort="43" velocity="1.95"/>
    <dynamics damping="10"/>
  </joint>

  <link name="arm_1_link">
    <!-- PAL: ixx 0.002471 iyy 0.006132 izz 0.006704 ixy -0.001809 ixz -0.001202 iyz 0.000494,
         principal moments 0.001557 0.005976 0.007774: A + B < C (physically impossible).
         Corrected: same principal axes and largest moment C, the two smaller moments each
         raised by (C - A - B)/2 + 0.0005 C -> principal 0.0016811 0.0061006 0.0077739. -->
    <inertial>
      <origin xyz="0.061191 -0.022397 -0.012835" rpy="0 0 0"/>
      <mass value="1.563428"/>
      <inertia ixx="0.00257849825" iyy="0.00620928238" izz="0.00676787125"
               ixy="-0.001780864" ixz="-0.00117010466" iyz="0.000440670798"/>
    </inertial>
    <collision name="arm_1_hub">
      <origin xyz="0 0 -0.0075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.052" length="0.092"/></geometry>
    </collision>
    <collision name="arm_1_beam">
      <origin xyz="0.0625 0.018 -0.031" rpy="0 0 0"/>
      <geometry><box size="0.125 0.07 0.07"/></geometry>
    </collision>
    <collision name="arm_1_housing">
      <origin xyz="0.125 0.018 -0.031" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.052" length="0.139"/></geometry>
    </collision>
  </link>

  <joint name="arm_2_joint" type="revolute">
    <parent link="arm_1_link"/>
    <child link="arm_2_link"/>
    <origin xyz="0.125 0.0195 -0.031" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796327" upper="1.090830782" effort="43" velocity="1.95"/>
    <dynamics damping="10"/>
  </joint>

  <link name="arm_2_link">
    <inertial>
      <origin xyz="0.030432 0.000229 -0.005942" rpy="0 0 0"/>
      <mass value="1.800397"/>
      <inertia ixx="0.001809" iyy="0.004333" izz="0.004341"
               ixy="0.000015" ixz="0.000254" iyz="0.000014"/>
    </inertial>
    <collision name="arm_2_hub">
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><cylinder radius="0.052" length="0.104"/></geometry>
    </collision>
    <collision name="arm_2_stub">
      <origin xyz="0.06325 0 -0.0015" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.0365"/></geometry>
    </collision>
  </link>

  <joint name="arm_3_joint" type="revolute">
    <parent link="arm_2_link"/>
    <child link="arm_3_link"/>
    <origin xyz="0.0895 0 -0.0015" rpy="-1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.534291735" upper="1.570796327" effort="26" velocity="2.35"/>
    <dynamics damping="10"/>
  </joint>

  <link name="arm_3_link">
    <inertial>
      <origin xyz="0.007418 -0.004361 -0.134194" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.019541" iyy="0.019936" izz="0.002864"
               ixy="-0.000105" ixz="-0.001717" iyz="0.000852"/>
    </inertial>
    <collision name="arm_3_tube">
      <origin xyz="0 0 -0.0805" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.179"/></geometry>
    </collision>
    <collision name="arm_3_elbow">
      <origin xyz="-0.02 0.006 -0.222" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.056" length="0.104"/></geometry>
    </collision>
  </link>

  <joint name="arm_4_joint" type="revolute">
    <parent link="arm_3_link"/>
    <child link="arm_4_link"/>
    <origin xyz="-0.02 -0.027 -0.222" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.392699082" upper="2.35619449" effort="26" velocity="2.35"/>
    <dynamics damping="10"/>
  </joint>

  <link name="arm_4_link">
    <inertial>
      <origin xyz="-0.095658 0.014666 0.018133" rpy="0 0 0"/>
      <mass value="1.432697"/>
      <inertia ixx="0.00204" iyy="0.008424" izz="0.008686"
               ixy="0.000725" ixz="-0.00115" iyz="-0.000204"/>
    </inertial>
    <collision name="arm_4_hub">
      <origin xyz="0 0 0.021" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.106"/></geometry>
    </collision>
    <collision name="arm_4_forearm">
      <origin xyz="-0.12 0.02 0.027" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.05" length="0.14"/></geometry>
    </collision>
  </link>

  <joint name="arm_5_joint" type="revolute">
    <parent link="arm_4_link"/>
    <child link="arm_5_link"/>
    <origin xyz="-0.162 0.02 0.027"
            rpy="1.5707963267948966 -1.5707963267948966 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395102" upper="2.094395102" effort="3" velocity="1.95"/>
    <dynamics damping="1"/>
  </joint>

  <link name="arm_5_link">
    <inertial>
      <origin xyz="0.001078 -0.000151 -0.077173" rpy="0 0 0"/>
      <mass value="0.9359143689"/>
      <inertia ixx="0.001036187977" iyy="0.000794527176" izz="0.00043983123"
               ixy="1.0622321e-7" ixz="1.9920336e-6" iyz="-2.56396107e-7"/>
    </inertial>
    <collision name="arm_5_tube">
      <origin xyz="0 0 0.044" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.112"/></geometry>
    </collision>
    <collision name="arm_5_wrist">
      <origin xyz="0 0 0.15" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
    </collision>
  </link>

  <joint name="arm_6_joint" type="revolute">
    <parent link="arm_5_link"/>
    <child link="arm_6_link"/>
    <origin xyz="0 0 0.15" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.413716694" upper="1.413716694" effort="6.6" velocity="1.76"/>
    <dynamics damping="1"/>
  </joint>

  <link name="arm_6_link">
    <inertial>
      <origin xyz="-0.000153 -0.003122 0.000183" rpy="0 0 0"/>
      <mass value="0.30275767222"/>
      <inertia ixx="3.29233557e-5" iyy="3.8533441e-5" izz="3.33282849e-5"
               ixy="6.31537395e-8" ixz="-4.567e-11" iyz="-2.01613083e-7"/>
    </inertial>
    <collision name="arm_6_box">
      <origin xyz="0.0135 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1094 0.0842 0.0416"/></geometry>
    </collision>
  </link>

  <joint name="arm_7_joint" type="revolute">
    <parent link="arm_6_link"/>
    <child link="arm_7_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395102" upper="2.094395102" effort="6.6" velocity="1.76"/>
    <dynamics damping="1"/>
  </joint>

  <link name="arm_7_link">
    <inertial>
      <origin xyz="0.00001 -0.000003 -0.007774" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.14959795e-5" iyy="1.13594084e-5" izz="2.01898985e-5"
               ixy="-1.390727e-7" ixz="5.93e-9" iyz="-1.78396e-8"/>
    </inertial>
    <!-- FT sensor and tool flange as one cylinder, arm_7 z 0.03 .. 0.0715 -->
    <collision name="wrist_ft">
      <origin xyz="0 0 0.05075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.0415"/></geometry>
    </collision>
  </link>

  <joint name="arm_tool_joint" type="fixed">
    <parent link="arm_7_link"/>
    <child link="arm_tool_link"/>
    <origin xyz="0 0 0.046" rpy="1.5707963267948966 -1.5707963267948966 3.141592653589793"/>
  </joint>

  <!-- PAL gives mass 0.1 and a zero tensor for the tool and FT links (humble-devel) -->
  <link name="arm_tool_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="wrist_ft_joint" type="fixed">
    <parent link="arm_tool_link"/>
    <child link="wrist_ft_link"/>
    <origin xyz="0.00785 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>

  <link name="wrist_ft_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="wrist_tool_joint" type="fixed">
    <parent link="wrist_ft_link"/>
    <child link="wrist_ft_tool_link"/>
    <origin xyz="0 0 0.012725" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
  </joint>

  <link name="wrist_ft_tool_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>

  <joint name="gripper_joint" type="fixed">
    <parent link="wrist_ft_tool_link"/>
    <child link="gripper_link"/>
    <origin xyz="0.01 0 0" rpy="1.5707963267948966 1.5707963267948966 -1.5707963267948966"/>
  </joint>

  <link name="gripper_link">
    <inertial>
      <origin xyz="-0.000294 0.000291 -0.033086" rpy="0 0 0"/>
      <mass value="0.60266"/>
      <inertia ixx="0.000693" iyy="0.001024" izz="0.000672"
               ixy="0.000045" ixz="0" iyz="0"/>
    </inertial>
    <collision name="gripper_body">
      <origin xyz="0 0 -0.0399" rpy="0 0 0"/>
      <geometry><box size="0.1032 0.078 0.1162"/></geometry>
    </collision>
  </link>

  <joint name="gripper_right_finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="gripper_right_finger_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.045" effort="16" velocity="0.05"/>
    <dynamics damping="80"/>
  </joint>

  <!-- finger tensors: PAL ixx 0.000232 iyy 0.000224 izz 0.000029 ixy -0.000005
       ixz -0.000032 iyz 0.000036 violate A + B >= C (principal 1.817e-5 2.2256e-4 2.4427e-4);
       corrected as arm_1 -> principal 2.0066e-5 2.24452e-4 2.44274e-4 -->
  <link name="gripper_right_finger_link">
    <inertial>
      <origin xyz="-0.00447 0.010766 -0.121013" rpy="0 0 0"/>
      <mass value="0.10998"/>
      <inertia ixx="0.000232711309" iyy="0.00022527128" izz="3.08097204e-5"
               ixy="-4.13954658e-6" ixz="-3.16799828e-5" iyz="3.57675985e-5"/>
    </inertial>
    <collision name="gripper_right_finger">
      <origin xyz="0.005 0 -0.165" rpy="0 0 3.1415"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
    </collision>
  </link>

  <joint name="gripper_left_finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="gripper_left_finger_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.045" effort="16" velocity="0.05"/>
    <dynamics damping="80"/>
  </joint>

  <link name="gripper_left_finger_link">
    <inertial>
      <origin xyz="-0.00447 0.010766 -0.121013" rpy="0 0 0"/>
      <mass value="0.10998"/>
      <inertia ixx="0.000232711309" iyy="0.00022527128" izz="3.08097204e-5"
               ixy="-4.13954658e-6" ixz="-3.16799828e-5" iyz="3.57675985e-5"/>
    </inertial>
    <collision name="gripper_left_finger">
      <origin xyz="-0.005 0 -0.165" rpy="0 0 3.1415"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
    </collision>
  </link>

  <joint name="gripper_grasping_frame_joint" type="fixed">
    <parent link="gripper_link"/>
    <child link="gripper_grasping_frame"/>
    <origin xyz="0 0 -0.12" rpy="-1.5708 1.5708 0"/>
  </joint>

  <link name="gripper_grasping_frame"/>
</robot>
