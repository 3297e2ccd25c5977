<?xml version="1.0"?>
<!-- furrow test fixture: kinematic skeleton of a single-arm TIAGo (wrist-2017 + FT + PAL
     gripper), written from the joint table in shared/notes/tiago.md Sec. 1-2. Kinematics only (no
     inertias, no geometry). The real model is models/tiago/tiago.urdf. -->
<robot name="tiago_skeleton">
  <link name="base_footprint"/>
  <link name="base_link"/>
  <link name="torso_fixed_link"/>
  <link name="torso_lift_link"/>
  <link name="arm_1_link"/>
  <link name="arm_2_link"/>
  <link name="arm_3_link"/>
  <link name="arm_4_link"/>
  <link name="arm_5_link"/>
  <link name="arm_6_link"/>
  <link name="arm_7_link"/>
  <link name="arm_tool_link"/>
  <link name="wrist_ft_link"/>
  <link name="wrist_ft_tool_link"/>
  <link name="gripper_link"/>
  <link name="gripper_right_finger_link"/>
  <link name="gripper_left_finger_link"/>
  <link name="gripper_grasping_frame"/>
  <link name="head_1_link"/>
  <link name="head_2_link"/>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.0985" rpy="0 0 0"/>
  </joint>
  <joint name="torso_fixed_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_fixed_link"/>
    <origin xyz="-0.062 0 0.193" rpy="0 0 0"/>
  </joint>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="torso_fixed_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="0 0 0.597" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.35" velocity="0.07" effort="2000"/>
  </joint>
  <joint name="arm_1_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="arm_1_link"/>
    <origin xyz="0.15505 0.014 -0.151" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.748893572" velocity="1.95" effort="43"/>
  </joint>
  <joint name="arm_2_joint" type="revolute">
    <parent link="arm_1_link"/>
    <child link="arm_2_link"/>
    <origin xyz="0.125 0.0195 -0.031" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796327" upper="1.090830782" velocity="1.95" effort="43"/>
  </joint>
  <joint name="arm_3_joint" type="revolute">
    <parent link="arm_2_link"/>
    <child link="arm_3_link"/>
    <origin xyz="0.0895 0 -0.0015" rpy="-1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.534291735" upper="1.570796327" velocity="2.35" effort="26"/>
  </joint>
  <joint name="arm_4_joint" type="revolute">
    <parent link="arm_3_link"/>
    <child link="arm_4_link"/>
    <origin xyz="-0.02 -0.027 -0.222" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.392699082" upper="2.35619449" velocity="2.35" effort="26"/>
  </joint>
  <joint name="arm_5_joint" type="revolute">
    <parent link="arm_4_link"/>
    <child link="arm_5_link"/>
    <origin xyz="-0.162 0.02 0.027" rpy="1.5707963267948966 -1.5707963267948966 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395102" upper="2.094395102" velocity="1.95" effort="3"/>
  </joint>
  <joint name="arm_6_joint" type="revolute">
    <parent link="arm_5_link"/>
    <child link="arm_6_link"/>
    <origin xyz="0 0 0.15" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.413716694" upper="1.413716694" velocity="1.76" effort="6.6"/>
  </joint>
  <joint name="arm_7_joint" type="revolute">
    <parent link="arm_6_link"/>
    <child link="arm_7_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395102" upper="2.094395102" velocity="1.76" effort="6.6"/>
  </joint>
  <joint name="arm_tool_joint" type="fixed">
    <parent link="arm_7_link"/>
    <child link="arm_tool_link"/>
    <origin xyz="0 0 0.046" rpy="1.5707963267948966 -1.5707963267948966 3.141592653589793"/>
  </joint>
  <joint name="wrist_ft_joint" type="fixed">
    <parent link="arm_tool_link"/>
    <child link="wrist_ft_link"/>
    <origin xyz="0.00785 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <joint name="wrist_tool_joint" type="fixed">
    <parent link="wrist_ft_link"/>
    <child link="wrist_ft_tool_link"/>
    <origin xyz="0 0 0.012725" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
  </joint>
  <joint name="gripper_joint" type="fixed">
    <parent link="wrist_ft_tool_link"/>
    <child link="gripper_link"/>
    <origin xyz="0.01 0 0" rpy="1.5707963267948966 1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <joint name="gripper_right_finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="gripper_right_finger_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.045" velocity="0.05" effort="16"/>
  </joint>
  <joint name="gripper_left_finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="gripper_left_finger_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.045" velocity="0.05" effort="16"/>
  </joint>
  <joint name="gripper_grasping_frame_joint" type="fixed">
    <parent link="gripper_link"/>
    <child link="gripper_grasping_frame"/>
    <origin xyz="0 0 -0.12" rpy="-1.5707963267948966 1.5707963267948966 0"/>
  </joint>
  <joint name="head_1_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="head_1_link"/>
    <origin xyz="0.182 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.308997" upper="1.308997" velocity="3.0" effort="5.197"/>
  </joint>
  <joint name="head_2_joint" type="revolute">
    <parent link="head_1_link"/>
    <child link="head_2_link"/>
    <origin xyz="0.005 0 0.098" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.047198" upper="0.785398" velocity="3.0" effort="2.77"/>
  </joint>
</robot>
