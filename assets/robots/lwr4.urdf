<?xml version="1.0"?>
<!-- KUKA LWR 4+ (7 DoF), written for isoemp from published kinematic facts.
     Kinematics: CentroEPiaggio/kuka-lwr lwr_description/model/kuka_lwr.urdf.xacro
     (commit f9b638a, "CEP"; epfl-lasa/kuka-lwr-ros has the same numbers). Base frame
     lwr_base_link on the mounting face, z up; flange frame lwr_7_link (identity orientation at
     the zero pose, flange at z = 1.1785 m). CEP's Gazebo "*_joint_stiffness" joints are left out.
     Where sources disagree (base to A2: 0.3105 CEP/EPFL vs 0.310 KDL/DQ; A5 to flange: 0.078
     CEP vs 0 KDL) we follow CEP, the URDF form. Limits and speeds: CEP/EPFL. Geometry is our
     own rough primitive model of the link shapes; masses and inertias are estimates of the
     right order (about 16 kg for the arm), not manufacturer data.
     Acceleration limits: URDF has no attribute for them and none of the sources above gives
     one, so isoemp applies its stated rule, 5 x the velocity limit (full speed in 0.2 s);
     a scene's "limits.acceleration" overrides it (README "Limits of the robot"). -->
<robot name="lwr4">
  <material name="kuka_orange"><color rgba="0.96 0.47 0.13 1"/></material>
  <material name="kuka_grey"><color rgba="0.55 0.56 0.58 1"/></material>
  <material name="flange_black"><color rgba="0.12 0.12 0.12 1"/></material>
  <!-- base: mounting foot, 0.110 m up to A1 (CEP) -->
  <link name="lwr_base_link">
    <visual>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.11"/></geometry>
      <material name="kuka_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.11"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00482917" ixy="0" ixz="0" iyy="0.00482917" iyz="0" izz="0.005625"/>
    </inertial>
  </link>
  <link name="lwr_1_link">
    <visual>
      <origin xyz="0 0 0.08225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1645"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.08225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1645"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.1645" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1645" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.10025" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.0114751" ixy="0" ixz="0" iyy="0.0114751" iyz="0" izz="0.00486"/>
    </inertial>
  </link>
  <link name="lwr_2_link">
    <visual>
      <origin xyz="0 0 0.082" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.164"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.082" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.164"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.164" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.164" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.01143" ixy="0" ixz="0" iyy="0.01143" iyz="0" izz="0.00486"/>
    </inertial>
  </link>
  <link name="lwr_3_link">
    <visual>
      <origin xyz="0 0 0.082" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.164"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.082" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.164"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.164" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.164" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.01143" ixy="0" ixz="0" iyy="0.01143" iyz="0" izz="0.00486"/>
    </inertial>
  </link>
  <link name="lwr_4_link">
    <visual>
      <origin xyz="0 0 0.082" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.164"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.082" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.164"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.164" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.164" rpy="0 0 0"/>
      <geometry><sphere radius="0.06"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.01143" ixy="0" ixz="0" iyy="0.01143" iyz="0" izz="0.00486"/>
    </inertial>
  </link>
  <link name="lwr_5_link">
    <visual>
      <origin xyz="0 0 0.0785" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.157"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0785" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.157"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.157" rpy="0 0 0"/>
      <geometry><sphere radius="0.055"/></geometry>
      <material name="kuka_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.157" rpy="0 0 0"/>
      <geometry><sphere radius="0.055"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.095" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.00639979" ixy="0" ixz="0" iyy="0.00639979" iyz="0" izz="0.00257125"/>
    </inertial>
  </link>
  <link name="lwr_6_link">
    <visual>
      <origin xyz="0 0 0.024" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.048"/></geometry>
      <material name="kuka_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.024" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.048"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.048" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="kuka_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.048" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.0018112" ixy="0" ixz="0" iyy="0.0018112" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <!-- flange (CEP: lwr_7_link, on the A6 axis 0.078 beyond A5) -->
  <link name="lwr_7_link">
    <visual>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.02"/></geometry>
      <material name="flange_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.02"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00013" ixy="0" ixz="0" iyy="0.00013" iyz="0" izz="0.00024"/>
    </inertial>
  </link>
  <!-- A1: origin 0 0 0.110, axis 0 0 1 (CEP); limit +-170 deg, 110 deg/s, 176 Nm (CEP/EPFL) -->
  <joint name="a1_joint" type="revolute">
    <parent link="lwr_base_link"/>
    <child link="lwr_1_link"/>
    <origin xyz="0 0 0.110" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" velocity="1.9199" effort="176"/>
  </joint>
  <!-- A2: origin 0 0 0.2005, axis 0 -1 0 (CEP); limit +-120 deg, 110 deg/s, 176 Nm (CEP/EPFL) -->
  <joint name="a2_joint" type="revolute">
    <parent link="lwr_1_link"/>
    <child link="lwr_2_link"/>
    <origin xyz="0 0 0.2005" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0944" upper="2.0944" velocity="1.9199" effort="176"/>
  </joint>
  <!-- E1: origin 0 0 0.200, axis 0 0 1 (CEP); limit +-170 deg, 128 deg/s, 100 Nm (CEP/EPFL) -->
  <joint name="e1_joint" type="revolute">
    <parent link="lwr_2_link"/>
    <child link="lwr_3_link"/>
    <origin xyz="0 0 0.200" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" velocity="2.234" effort="100"/>
  </joint>
  <!-- A3: origin 0 0 0.200, axis 0 1 0 (CEP); limit +-120 deg, 128 deg/s, 100 Nm (CEP/EPFL) -->
  <joint name="a3_joint" type="revolute">
    <parent link="lwr_3_link"/>
    <child link="lwr_4_link"/>
    <origin xyz="0 0 0.200" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" velocity="2.234" effort="100"/>
  </joint>
  <!-- A4: origin 0 0 0.200, axis 0 0 1 (CEP); limit +-170 deg, 204 deg/s, 100 Nm (CEP/EPFL) -->
  <joint name="a4_joint" type="revolute">
    <parent link="lwr_4_link"/>
    <child link="lwr_5_link"/>
    <origin xyz="0 0 0.200" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" velocity="3.5605" effort="100"/>
  </joint>
  <!-- A5: origin 0 0 0.190, axis 0 -1 0 (CEP); limit +-120 deg, 184 deg/s, 38 Nm (CEP/EPFL) -->
  <joint name="a5_joint" type="revolute">
    <parent link="lwr_5_link"/>
    <child link="lwr_6_link"/>
    <origin xyz="0 0 0.190" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0944" upper="2.0944" velocity="3.2114" effort="38"/>
  </joint>
  <!-- A6: origin 0 0 0.078, axis 0 0 1 (CEP); limit +-170 deg, 184 deg/s, 38 Nm (CEP/EPFL) -->
  <joint name="a6_joint" type="revolute">
    <parent link="lwr_6_link"/>
    <child link="lwr_7_link"/>
    <origin xyz="0 0 0.078" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" velocity="3.2114" effort="38"/>
  </joint>
</robot>
