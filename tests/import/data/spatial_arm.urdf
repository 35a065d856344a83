<?xml version="1.0"?>
<!-- A spatial arm with everything a chain can hold: rpy origins, an oblique axis, a prismatic joint, a
     mimic joint, fixed joints and a branch that is not on the chain (the camera). -->
<robot name="spatial_arm">
  <link name="world"/>
  <link name="base"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="l4"/>
  <link name="flange"/>
  <link name="camera"/>
  <joint name="mount" type="fixed">
    <parent link="world"/><child link="base"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0 0 0.5"/>
  </joint>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.4" rpy="0.1 0.2 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.05 0 0.2" rpy="-1.5707963267948966 0 0"/><axis xyz="0.6 0 0.8"/>
    <limit lower="-1" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0.3 0.1 0" rpy="0 0.4 0"/><axis xyz="1 0 0"/>
    <limit lower="0.1" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="j4" type="revolute">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="j2" multiplier="0.5" offset="0.1"/>
  </joint>
  <joint name="flange_joint" type="fixed">
    <parent link="l4"/><child link="flange"/>
    <origin xyz="0.2 0 0.05" rpy="0 0.3 0"/>
  </joint>
  <joint name="camera_joint" type="fixed">
    <parent link="l2"/><child link="camera"/>
    <origin xyz="0 0 0.1"/>
  </joint>
</robot>
