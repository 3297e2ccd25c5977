<?xml version="1.0"?>
<!-- furrow test fixture: planar 3R arm in the x-y plane of "base", link lengths 0.5, 0.4, 0.3 m.
     Closed form: tool = (sum_i l_i cos(q1+..+qi), sum_i l_i sin(q1+..+qi), 0.1), yaw q1+q2+q3.
     A second branch (base -> branch_joint -> branch_link) is not on the arm. -->
<robot name="planar3">
  <link name="base"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="tool"/>
  <link name="tool_marker"/>
  <link name="branch_link"/>
  <joint name="joint1" type="revolute">
    <parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="10"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" velocity="2" effort="10"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" velocity="2" effort="10"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="link3"/><child link="tool"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="marker_joint" type="fixed">
    <parent link="tool"/><child link="tool_marker"/>
    <origin xyz="0 0.05 0" rpy="0 0 0"/>
  </joint>
  <joint name="branch_joint" type="revolute">
    <parent link="base"/><child link="branch_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
</robot>
