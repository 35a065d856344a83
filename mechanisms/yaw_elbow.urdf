<?xml version="1.0"?>
<!-- The spatial elbow arm of elbow.cpp written as a robot description: a yaw joint about the vertical axis
     carries a shoulder and an elbow about horizontal axes, links 1 and 0.8. The elbow's frame is turned
     about x by pi/2, so that its axis is written as z: the same arm, through URDF's rpy. -->
<robot name="yaw_elbow">
  <link name="base"/>
  <link name="turret"/>
  <link name="upper_arm"/>
  <link name="forearm"/>
  <link name="wrist"/>
  <joint name="yaw" type="continuous">
    <parent link="base"/><child link="turret"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="turret"/><child link="upper_arm"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.6" upper="0.6" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/>
    <origin xyz="1 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="0.2" upper="1.4" effort="1" velocity="1"/>
  </joint>
  <joint name="wrist_joint" type="fixed">
    <parent link="forearm"/><child link="wrist"/>
    <origin xyz="0.8 0 0"/>
  </joint>
</robot>
