<?xml version="1.0"?>
<!-- furrow test fixture: every supported joint type with skewed axes and rotated origins, fixed
     joints between movable ones, and a continuous joint. For Jacobian-vs-finite-difference tests. -->
<robot name="mixed">
  <link name="root"/>
  <link name="a"/>
  <link name="a_fixed"/>
  <link name="b"/>
  <link name="c"/>
  <link name="d"/>
  <link name="tip"/>
  <joint name="slide" type="prismatic">
    <parent link="root"/><child link="a"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0.3 -0.2 0.1"/><axis xyz="0.2 0.3 1"/>
    <limit lower="-0.4" upper="0.4" velocity="0.5" effort="100"/>
  </joint>
  <joint name="a_fix" type="fixed">
    <parent link="a"/><child link="a_fixed"/>
    <origin xyz="0.05 0.1 0.2" rpy="1.0 0.2 -0.7"/>
  </joint>
  <joint name="spin" type="continuous">
    <parent link="a_fixed"/><child link="b"/>
    <origin xyz="0.2 0 0.1" rpy="0 0.5 0"/><axis xyz="1 1 0"/>
    <limit velocity="3" effort="5"/>
  </joint>
  <joint name="hinge" type="revolute">
    <parent link="b"/><child link="c"/>
    <origin xyz="0 0.3 0" rpy="-0.4 0 1.2"/><axis xyz="0 -1 0.5"/>
    <limit lower="-2" upper="2" velocity="1" effort="5"/>
  </joint>
  <joint name="hinge2" type="revolute">
    <parent link="c"/><child link="d"/>
    <origin xyz="0.25 0.05 -0.1" rpy="0.9 -1.1 0.3"/><axis xyz="1 0 0"/>
    <limit lower="-1.5" upper="1.5" velocity="1" effort="5"/>
  </joint>
  <joint name="tip_fix" type="fixed">
    <parent link="d"/><child link="tip"/>
    <origin xyz="0.1 0.2 0.15" rpy="0.1 0.2 0.3"/>
  </joint>
</robot>
