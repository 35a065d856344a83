<?xml version="1.0"?>
<!-- The paper's planar RRR arm: links 4, 2, 1, each joint in [-pi/3, pi/3]. -->
<robot name="planar3r">
  <link name="base"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="tool"/>
  <joint name="joint1" type="revolute">
    <parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.0471975511965976" upper="1.0471975511965976" effort="1" velocity="1"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="4 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.0471975511965976" upper="1.0471975511965976" effort="1" velocity="1"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="2 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.0471975511965976" upper="1.0471975511965976" effort="1" velocity="1"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="link3"/><child link="tool"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
</robot>
