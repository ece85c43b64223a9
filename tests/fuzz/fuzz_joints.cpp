// libFuzzer target: a joint path CSV (isoemp retime --joints) on the planar 3R robot, then
// its retiming, fastest and follow.
#include <string>

#include "common/error.h"
#include "dynamics/joint_limits.h"
#include "fuzz_support.h"
#include "kinematics/robot_model.h"
#include "report/joint_path_csv.h"
#include "timing/retiming.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const isoemp::RobotModel model =
      isoemp::RobotModel::from_urdf_file(std::string(ISOEMP_ASSETS_DIR) + "/robots/planar3r.urdf");
  static const isoemp::JointLimits limits =
      isoemp::joint_limits(model, isoemp::LimitSettings{}, "fuzz");
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const isoemp::TimedJointPath path = isoemp::parse_joint_path_csv(text, "fuzz.csv", model);
    double dt = 0.0;
    const Eigen::MatrixXd q = path.uniform(dt);
    isoemp::TimingSettings s;
    // Bounded work per input (an instrumented RNE call takes about 0.1 ms): a coarse grid, a
    // low rate and few delivered samples; more is the Error the harness expects.
    s.grid = 50;
    s.rate = 10.0;
    s.max_samples = 300;
    for (isoemp::TimingMode mode : {isoemp::TimingMode::kFastest, isoemp::TimingMode::kFollow}) {
      s.mode = mode;
      isoemp::retime(q, dt, model, limits, s);
    }
  } catch (const isoemp::Error&) {
  }
  return 0;
}
