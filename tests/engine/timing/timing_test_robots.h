#pragma once

#include <string>

namespace isoemp::test {

// One revolute joint about z (no gravity torque), a 1 kg link 0.5 m out; limits as given.
inline std::string one_joint_urdf(double velocity, double effort = 100.0) {
  return R"(<robot name="one"><link name="b"/>
    <link name="l"><inertial><origin xyz="0.5 0 0"/><mass value="1"/>
      <inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial></link>
    <joint name="j" type="revolute"><parent link="b"/><child link="l"/><axis xyz="0 0 1"/>
      <limit lower="-10" upper="10" velocity=")" +
         std::to_string(velocity) + R"(" effort=")" + std::to_string(effort) +
         R"("/></joint></robot>)";
}

// A pendulum: one revolute joint about y, a 2 kg point-like link 0.5 m along x (gravity
// torque 2 * 9.81 * 0.5 cos q).
inline std::string pendulum_urdf(double effort) {
  return R"(<robot name="p"><link name="b"/>
    <link name="l"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial></link>
    <joint name="swing" type="revolute"><parent link="b"/><child link="l"/><axis xyz="0 1 0"/>
      <limit lower="-3" upper="3" velocity="5" effort=")" +
         std::to_string(effort) + R"("/></joint></robot>)";
}

}  // namespace isoemp::test
