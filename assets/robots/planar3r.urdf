<?xml version="1.0"?>
<!-- Planar 3R arm for the letter-writing toy problem (Maeda et al. 2016, Fig. 4-5). The chain
     follows the generic planar 3R of petercorke/robotics-toolbox-python Planar3.py (a9ed8d4):
     three revolute joints about z at (0,0,0), (L1,0,0), (L2,0,0), a fixed tool at (L3,0,0);
     x = L1 c1 + L2 c12 + L3 c123. Link lengths L = (0.5, 0.4, 0.3) m, the second reference set
     of the project's robot facts. RTB gives no limits; ours are a project choice that
     restricts the workspace as in the paper's toy problem: joint 1 within +-90 deg (the arm
     works in the half-plane x > 0 only) and the elbows within +-120 deg (no folding back, so
     the region near the base is out of reach). The arm moves in the x-y plane.
     Acceleration limits: URDF has no attribute for them and none of the sources above gives
     one, so isoemp applies its stated rule, 5 x the velocity limit (full speed in 0.2 s);
     a scene's "limits.acceleration" overrides it (README "Limits of the robot"). -->
<robot name="planar3r">
  <material name="link_blue"><color rgba="0.20 0.42 0.75 1"/></material>
  <material name="joint_grey"><color rgba="0.30 0.31 0.33 1"/></material>
  <material name="tool_red"><color rgba="0.85 0.2 0.15 1"/></material>
  <!-- base: a pedestal below joint 1 -->
  <link name="base_link">
    <visual>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
      <material name="joint_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.05"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 -0.045" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.003325" ixy="0" ixz="0" iyy="0.003325" iyz="0" izz="0.0054"/>
    </inertial>
  </link>
  <!-- link 1: L1 = 0.5 m -->
  <link name="link_1">
    <visual>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <geometry><box size="0.5 0.04 0.03"/></geometry>
      <material name="link_blue"/>
    </visual>
    <collision>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <geometry><box size="0.5 0.04 0.03"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
      <material name="link_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0003125" ixy="0" ixz="0" iyy="0.0313625" iyz="0" izz="0.03145"/>
    </inertial>
  </link>
  <!-- link 2: L2 = 0.4 m -->
  <link name="link_2">
    <visual>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <geometry><box size="0.4 0.04 0.03"/></geometry>
      <material name="link_blue"/>
    </visual>
    <collision>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <geometry><box size="0.4 0.04 0.03"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
      <material name="link_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00025" ixy="0" ixz="0" iyy="0.01609" iyz="0" izz="0.01616"/>
    </inertial>
  </link>
  <!-- link 3: L3 = 0.3 m -->
  <link name="link_3">
    <visual>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.04 0.03"/></geometry>
      <material name="link_blue"/>
    </visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.04 0.03"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
      <material name="link_blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.04"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.000166667" ixy="0" ixz="0" iyy="0.00606" iyz="0" izz="0.00610667"/>
    </inertial>
  </link>
  <!-- pen tip -->
  <link name="tool">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="tool_red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="8e-06" ixy="0" ixz="0" iyy="8e-06" iyz="0" izz="8e-06"/>
    </inertial>
  </link>
  <!-- joint 1: origin (0 0 0), axis z (Planar3.py form); limits and 2 rad/s: project choice -->
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="1.5708" velocity="2.0" effort="20"/>
  </joint>
  <!-- joint 2: origin (0.5 0 0), axis z (Planar3.py form); limits and 2 rad/s: project choice -->
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" velocity="2.0" effort="20"/>
  </joint>
  <!-- joint 3: origin (0.4 0 0), axis z (Planar3.py form); limits and 2 rad/s: project choice -->
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" velocity="2.0" effort="20"/>
  </joint>
  <!-- tool at L3 = 0.3 m -->
  <joint name="tool_joint" type="fixed">
    <parent link="link_3"/>
    <child link="tool"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
</robot>
