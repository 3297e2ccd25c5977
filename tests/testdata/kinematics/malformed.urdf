<?xml version="1.0"?>
<robot name="broken">
  <link name="base"/>
  <link name="arm">
  <joint name="j" type="revolute">
    <parent link="base"/><child link="arm"/>
</robot>
