// The AVX2 copy of forward_kinematics (common/cpu_dispatch.h), which the library runs on a CPU
// that has AVX2, must return the bits of the plain x86-64 copy. tests/CMakeLists.txt compiles
// forward_kinematics.cpp once more without the clone, as forward_kinematics_plain.
#include <cstring>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "kinematics/forward_kinematics.h"
#include "kinematics/robot_model.h"
#include "support/test_paths.h"

namespace isoemp {
void forward_kinematics_plain(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                              KinematicsWorkspace& ws);
namespace {

bool same_bits(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 16) == 0;
}

// Nine joints, more than one batch of sines: turned origins, a skew axis, a prismatic and a
// continuous joint, besides principal axes of either sign.
std::string nine_joint_urdf() {
  const char* joints[][4] = {{"revolute", "0 0 0.3", "0 0 0", "0 0 1"},
                             {"revolute", "0.1 0 0.2", "0.3 0 0", "0 -1 0"},
                             {"continuous", "0 0.2 0", "0 0 0.5", "1 0 0"},
                             {"revolute", "0 0 0.25", "0 0 0", "0.6 0 0.8"},
                             {"prismatic", "0.05 0 0", "0 0.2 0", "1 0 0"},
                             {"revolute", "0 0 0.2", "0.1 0.2 0.3", "0 1 0"},
                             {"revolute", "0 0 0.1", "0 0 0", "0 0 -1"},
                             {"revolute", "0.02 0.01 0.1", "0 0 0", "1 0 0"},
                             {"revolute", "0 0 0.05", "0 0.4 0", "0 0 1"}};
  std::string urdf = "<robot name=\"nine\"><link name=\"l0\"/>";
  for (int i = 0; i < 9; ++i) {
    const std::string parent = "l" + std::to_string(i), child = "l" + std::to_string(i + 1);
    urdf += "<link name=\"" + child + "\"/><joint name=\"j" + std::to_string(i) + "\" type=\"" +
            joints[i][0] + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
            "\"/><origin xyz=\"" + joints[i][1] + "\" rpy=\"" + joints[i][2] + "\"/><axis xyz=\"" +
            joints[i][3] +
            "\"/><limit lower=\"-3\" upper=\"3\" velocity=\"1\" effort=\"1\"/></joint>";
  }
  return urdf + "</robot>";
}

TEST(ForwardKinematicsClone, TheAvx2CopyReturnsThePlainCopysBits) {
#if defined(__x86_64__)
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "no AVX2 here: the plain copy runs";
#endif
  std::vector<RobotModel> robots;
  for (const char* name : {"lwr4", "irb140", "scara", "planar3r"}) {
    robots.push_back(
        RobotModel::from_urdf_file(test::asset(std::string("robots/") + name + ".urdf")));
  }
  robots.push_back(RobotModel::from_urdf_string(nine_joint_urdf(), "nine.urdf"));
  std::mt19937_64 rng(3);
  // Within the limits and far beyond them, up to where the sines leave the fast path (1e6 rad).
  std::uniform_real_distribution<double> unit(-1.0, 1.0), exponent(-3.0, 7.0);
  for (const RobotModel& model : robots) {
    KinematicsWorkspace dispatched(model), plain(model);
    Eigen::VectorXd q(model.dof());
    for (int trial = 0; trial < 5000; ++trial) {
      for (int i = 0; i < model.dof(); ++i) q[i] = unit(rng) * std::pow(10.0, exponent(rng));
      forward_kinematics(model, q, dispatched);
      forward_kinematics_plain(model, q, plain);
      ASSERT_TRUE(same_bits(dispatched.end, plain.end)) << model.name() << " trial " << trial;
      for (int i = 0; i < model.dof(); ++i) {
        ASSERT_TRUE(same_bits(dispatched.joint_frames[i], plain.joint_frames[i]))
            << model.name() << " joint " << i;
        ASSERT_EQ(std::memcmp(dispatched.axes[i].data(), plain.axes[i].data(), 3 * sizeof(double)),
                  0)
            << model.name() << " joint " << i;
      }
    }
  }
}

}  // namespace
}  // namespace isoemp
