<?xml version="1.0"?>
<!-- ABB IRB 140 (6 DoF), written for isoemp from published kinematic facts.
     Lengths: the data-sheet values common to 4rtur1t0/ARTE robots/ABB/IRB140/parameters.m
     (commit 1a6a7a0), petercorke/robotics-toolbox-python IRB140.py (a9ed8d4),
     GitSRealpe/abb_irb140_ros_sim (195899d) and RobotLocomotion/drake irb_140.urdf (204bff8):
     d1 = 0.352, a1 = 0.070, a2 = 0.360, d4 = 0.380, d6 = 0.065, in the ROS-Industrial frame
     convention (x forward, z up, tool0 z out of the flange). The J4/J5 split 0.2185/0.1615 of
     d4 is from DRAKE and solid-sinusoid/abb_irb140_packages (628c75b, "SSN"). Zero pose: upper
     arm vertical, forearm horizontal; tool0 at (0.515, 0, 0.712).
     Limits where sources disagree: J2 -90..110 deg and J3 -230..50 deg (SSN, DRAKE, RKC) rather
     than ARTE's +-100 / -220..60; J5 +-120 deg (ARTE, RTBPY, DRAKE, RKC) rather than SSN's +-115.
     Speeds: ARTE's set (200/200/260/360/360/450 deg/s), the one attributed to the data sheet.
     Geometry: our own rough primitives; masses of the right order (about 98 kg in all).
     Acceleration limits: URDF has no attribute for them and none of the sources above gives
     one, so isoemp applies its stated rule, 5 x the velocity limit (full speed in 0.2 s);
     a scene's "limits.acceleration" overrides it (README "Limits of the robot"). -->
<robot name="irb140">
  <material name="abb_orange"><color rgba="0.93 0.46 0.0 1"/></material>
  <material name="abb_grey"><color rgba="0.35 0.36 0.38 1"/></material>
  <material name="flange_black"><color rgba="0.12 0.12 0.12 1"/></material>
  <!-- base: foot and turntable housing; J1 axis through the origin -->
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.3 0.26 0.1"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.3 0.26 0.1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.11" length="0.12"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.11" length="0.12"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.08" rpy="0 0 0"/>
      <mass value="30"/>
      <inertia ixx="0.269" ixy="0" ixz="0" iyy="0.325" iyz="0" izz="0.394"/>
    </inertial>
  </link>
  <!-- link 1: rotating column up to the J2 axis (0.070 forward, 0.352 up) -->
  <link name="link_1">
    <visual>
      <origin xyz="0 0 0.285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.13"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.285" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.13"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.070 0 0.352" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.085" length="0.17"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0.070 0 0.352" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.085" length="0.17"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.03 0 0.3" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="0.116667" ixy="0" ixz="0" iyy="0.116667" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <!-- link 2: upper arm, J2 to J3 = 0.360 (data sheet a2) -->
  <link name="link_2">
    <visual>
      <origin xyz="0 -0.095 0.18" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.36"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0 -0.095 0.18" rpy="0 0 0"/>
      <geometry><box size="0.1 0.09 0.36"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.02 0.36" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.075" length="0.12"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0 -0.02 0.36" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.075" length="0.12"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 -0.07 0.18" rpy="0 0 0"/>
      <mass value="15"/>
      <inertia ixx="0.172125" ixy="0" ixz="0" iyy="0.1745" iyz="0" izz="0.022625"/>
    </inertial>
  </link>
  <!-- link 3: elbow housing and forearm to the J4 split (0.2185, DRAKE/SSN) -->
  <link name="link_3">
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.14 0.14 0.14"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.14 0.14 0.14"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1185 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.055" length="0.2"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0.1185 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.055" length="0.2"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.06 0 0.01" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.0392" ixy="0" ixz="0" iyy="0.098" iyz="0" izz="0.098"/>
    </inertial>
  </link>
  <!-- link 4: forearm tube, 0.1615 to the wrist centre J5 -->
  <link name="link_4">
    <visual>
      <origin xyz="0.07 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.05" length="0.14"/></geometry>
      <material name="abb_orange"/>
    </visual>
    <collision>
      <origin xyz="0.07 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.05" length="0.14"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.07 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.00903333" ixy="0" ixz="0" iyy="0.00903333" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <!-- link 5: wrist, J5 to the flange 0.065 (d6) -->
  <link name="link_5">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.048"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.048"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.03 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00221867" ixy="0" ixz="0" iyy="0.00221867" iyz="0" izz="0.002304"/>
    </inertial>
  </link>
  <!-- link 6: flange disk -->
  <link name="link_6">
    <visual>
      <origin xyz="-0.0075 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.032" length="0.015"/></geometry>
      <material name="flange_black"/>
    </visual>
    <collision>
      <origin xyz="-0.0075 0 0" rpy="0 1.5707963 0"/>
      <geometry><cylinder radius="0.032" length="0.015"/></geometry>
    </collision>
    <inertial>
      <origin xyz="-0.0075 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="8.2425e-05" ixy="0" ixz="0" iyy="8.2425e-05" iyz="0" izz="0.0001536"/>
    </inertial>
  </link>
  <!-- tool0: ROS-I flange frame, z out of the flange -->
  <link name="tool0">
  </link>
  <!-- J1 axis z at the origin (all sources); +-180 deg (all); 200 deg/s (ARTE); effort: our estimate -->
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" velocity="3.4907" effort="150"/>
  </joint>
  <!-- J2: a1 0.070, d1 0.352 (data sheet via ARTE/RTBPY/GSR/DRAKE); -90..110 deg (SSN, DRAKE, RKC); 200 deg/s (ARTE); effort: our estimate -->
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.070 0 0.352" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5708" upper="1.9199" velocity="3.4907" effort="150"/>
  </joint>
  <!-- J3: a2 0.360 (data sheet); -230..50 deg (SSN, DRAKE, RKC); 260 deg/s (ARTE); effort: our estimate -->
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0 0.360" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-4.0143" upper="0.8727" velocity="4.5379" effort="80"/>
  </joint>
  <!-- J4: 0.2185 of d4 = 0.380 (DRAKE, SSN); +-200 deg (all); 360 deg/s (ARTE); effort: our estimate -->
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0.2185 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.4907" upper="3.4907" velocity="6.2832" effort="20"/>
  </joint>
  <!-- J5: 0.1615 of d4 (DRAKE, SSN); +-120 deg (ARTE, RTBPY, DRAKE, RKC); 360 deg/s (ARTE); effort: our estimate -->
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0.1615 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" velocity="6.2832" effort="20"/>
  </joint>
  <!-- J6: d6 0.065 (data sheet); +-400 deg (all); 450 deg/s (ARTE); effort: our estimate -->
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0.065 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-6.9813" upper="6.9813" velocity="7.854" effort="10"/>
  </joint>
  <!-- tool0: rpy (0, pi/2, 0), ROS-I convention (GSR, ARTE tool0) -->
  <joint name="joint_6-tool0" type="fixed">
    <parent link="link_6"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
</robot>
