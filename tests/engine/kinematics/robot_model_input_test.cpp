// URDFs that urdfdom accepts or half-builds but isoemp must refuse cleanly (found by fuzzing,
// tests/fuzz/regressions/urdf/).
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/error.h"
#include "kinematics/robot_model.h"

namespace isoemp {
namespace {

std::string error_of(const std::string& file, const std::string& tip) {
  std::ifstream in(std::string(ISOEMP_FUZZ_REGRESSIONS) + "/urdf/" + file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_FALSE(text.str().empty()) << file;
  try {
    RobotModel::from_urdf_string(text.str(), file, "", tip);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(RobotModelInput, JointsThatCloseALoopAreRefused) {
  // base -> c is the tree; a <-> b loop beside it. Walking up from a never ended.
  EXPECT_NE(error_of("loop_beside_root.urdf", "a").find("the joints form a loop through link"),
            std::string::npos)
      << error_of("loop_beside_root.urdf", "a");
  EXPECT_NE(error_of("loop_beside_root.urdf", "").find("form a loop"), std::string::npos);
}

TEST(RobotModelInput, AJointWhoseParentIsItsChildIsRefused) {
  EXPECT_NE(error_of("self_parent_joint.urdf", "").find("self_parent_joint.urdf: "),
            std::string::npos);
}

}  // namespace
}  // namespace isoemp
