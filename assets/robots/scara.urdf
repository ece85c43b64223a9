<?xml version="1.0"?>
<!-- 4-DoF RRPR SCARA after the Adept/Omron Cobra s600, written for isoemp from published
     kinematic facts. Chain and limits: BenjaminSchellenbeck/adept_experimental
     adept_cobra_s600_support/urdf/cobra_s600_macro.xacro (commit 8585384, "ADEPT"): base to J1
     0.342, inner link 0.325, outer link 0.275, quill 0.045 above the outer joint, 0.210 stroke,
     reach 0.600; matches the standard DH of petercorke/robotics-toolbox-python Cobra600.py
     (a9ed8d4). Where limits disagree we take ADEPT's full range (J1 +-105 deg, J2 +-150 deg)
     over RTB's narrower +-50 / +-88 deg: ADEPT is a support package with speeds filled in, RTB's
     look like a teaching choice. ADEPT's cosmetic flyover_cable_joint (mimics J1) is left out.
     tool0: on the quill axis, z down (rpy pi 0 0); at the zero pose (0.6, 0, 0.387).
     Geometry: our own rough primitives; masses of the right order (about 41 kg in all).
     Acceleration limits: URDF has no attribute for them and none of the sources above gives
     one, so isoemp applies its stated rule, 5 x the velocity limit (full speed in 0.2 s);
     a scene's "limits.acceleration" overrides it (README "Limits of the robot"). -->
<robot name="scara">
  <material name="cobra_white"><color rgba="0.88 0.88 0.86 1"/></material>
  <material name="cobra_grey"><color rgba="0.30 0.31 0.33 1"/></material>
  <material name="quill_steel"><color rgba="0.72 0.73 0.75 1"/></material>
  <!-- base column up to J1 (0.342, ADEPT) -->
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.24 0.24 0.03"/></geometry>
      <material name="cobra_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><box size="0.24 0.24 0.03"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.186" rpy="0 0 0"/>
      <geometry><cylinder radius="0.085" length="0.312"/></geometry>
      <material name="cobra_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.186" rpy="0 0 0"/>
      <geometry><cylinder radius="0.085" length="0.312"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="18"/>
      <inertia ixx="0.220446" ixy="0" ixz="0" iyy="0.220446" iyz="0" izz="0.09"/>
    </inertial>
  </link>
  <!-- inner link 0.325 (ADEPT) -->
  <link name="inner_link">
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.09"/></geometry>
      <material name="cobra_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.09"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.1625 0 0.045" rpy="0 0 0"/>
      <geometry><box size="0.325 0.12 0.07"/></geometry>
      <material name="cobra_white"/>
    </visual>
    <collision>
      <origin xyz="0.1625 0 0.045" rpy="0 0 0"/>
      <geometry><box size="0.325 0.12 0.07"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.325 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.08"/></geometry>
      <material name="cobra_white"/>
    </visual>
    <collision>
      <origin xyz="0.325 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.08"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.16 0 0.045" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.0277" ixy="0" ixz="0" iyy="0.2106" iyz="0" izz="0.2221"/>
    </inertial>
  </link>
  <!-- outer link 0.275 (ADEPT) -->
  <link name="outer_link">
    <visual>
      <origin xyz="0.1375 0 0.12" rpy="0 0 0"/>
      <geometry><box size="0.275 0.1 0.06"/></geometry>
      <material name="cobra_white"/>
    </visual>
    <collision>
      <origin xyz="0.1375 0 0.12" rpy="0 0 0"/>
      <geometry><box size="0.275 0.1 0.06"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.275 0 0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
      <material name="cobra_white"/>
    </visual>
    <collision>
      <origin xyz="0.275 0 0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0.14 0 0.12" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.0109333" ixy="0" ixz="0" iyy="0.0859333" iyz="0" izz="0.0883333"/>
    </inertial>
  </link>
  <!-- quill: slides along z through the outer link, 0.210 stroke (ADEPT) -->
  <link name="quill_link">
    <visual>
      <origin xyz="0 0 0.21" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.42"/></geometry>
      <material name="quill_steel"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.21" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.42"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.21" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.022104" ixy="0" ixz="0" iyy="0.022104" iyz="0" izz="0.000108"/>
    </inertial>
  </link>
  <!-- tool flange at the quill end -->
  <link name="quill_rotation_link">
    <visual>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.02"/></geometry>
      <material name="cobra_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.02"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="5.6875e-05" ixy="0" ixz="0" iyy="5.6875e-05" iyz="0" izz="9.375e-05"/>
    </inertial>
  </link>
  <link name="tool0"/>
  <!-- J1: 0.342 up (ADEPT); +-105 deg, 386 deg/s (ADEPT); effort: our estimate -->
  <joint name="inner_joint" type="revolute">
    <parent link="base_link"/>
    <child link="inner_link"/>
    <origin xyz="0 0 0.342" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.8326" upper="1.8326" velocity="6.737" effort="100"/>
  </joint>
  <!-- J2: inner link 0.325 (ADEPT); +-150 deg, 720 deg/s (ADEPT); effort: our estimate -->
  <joint name="outer_joint" type="revolute">
    <parent link="inner_link"/>
    <child link="outer_link"/>
    <origin xyz="0.325 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.618" upper="2.618" velocity="12.5664" effort="50"/>
  </joint>
  <!-- J3: outer link 0.275, 0.045 up (ADEPT); -0.210..0 m, 1.1 m/s (ADEPT); effort: our estimate -->
  <joint name="quill_prismatic_joint" type="prismatic">
    <parent link="outer_link"/>
    <child link="quill_link"/>
    <origin xyz="0.275 0 0.045" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.21" upper="0.0" velocity="1.1" effort="200"/>
  </joint>
  <!-- J4: about -z (ADEPT); +-360 deg, 1200 deg/s (ADEPT); effort: our estimate -->
  <joint name="quill_rotation_joint" type="revolute">
    <parent link="quill_link"/>
    <child link="quill_rotation_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-6.2832" upper="6.2832" velocity="20.944" effort="10"/>
  </joint>
  <!-- tool0 z down: rpy (pi, 0, 0) (ADEPT) -->
  <joint name="quill_rotation_link-tool0" type="fixed">
    <parent link="quill_rotation_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="3.141592653589793 0 0"/>
  </joint>
</robot>
