<?xml version="1.0"?>
<!-- A yaw-pitch arm with a wrist roll about the flange axis: the roll cannot move the flange point, the
     pitch of the wrist (offset from its axis) can. -->
<robot name="wrist">
  <link name="base"/><link name="a"/><link name="b"/><link name="c"/><link name="d"/><link name="tip"/>
  <joint name="yaw" type="revolute">
    <parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="pitch" type="revolute">
    <parent link="a"/><child link="b"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="wrist_pitch" type="revolute">
    <parent link="b"/><child link="c"/><origin xyz="0.7 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="wrist_roll" type="continuous">
    <parent link="c"/><child link="d"/><origin xyz="0.2 0 0"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="d"/><child link="tip"/><origin xyz="0.1 0 0"/>
  </joint>
</robot>
