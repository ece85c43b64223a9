#include "report/dynamics_check.h"

#include <filesystem>

#include "common/error.h"
#include "dynamics/joint_limits.h"
#include "policy/location_transform.h"
#include "report/atomic_file.h"
#include "report/result_reader.h"
#include "scene/scene.h"

namespace isoemp {

DynamicsCheck check_dynamics(const std::string& dir, const ReplaySettings& settings,
                             const std::string& out) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw Error(dir + ": not a results folder (no such folder)");
  const std::string base = (fs::path(dir) / "").string();
  if (!fs::exists(base + "joints.csv")) {
    throw Error(base + "joints.csv: missing (not a results folder of isoemp run?)");
  }
  if (!fs::exists(base + "scene.json")) {
    throw Error(base + "scene.json: missing (not a results folder of isoemp run?)");
  }
  const Scene scene = load_scene(base + "scene.json");
  RobotModel model = RobotModel::from_urdf_file(scene.resolve(scene.robot.urdf),
                                                scene.robot.base_link, scene.robot.tip_link);
  LocationParameters tool = LocationParameters::Zero();
  tool << scene.robot.tool_xyz, scene.robot.tool_rpy;
  model.set_tool(location_to_transform(tool));
  LimitSettings limits = scene.limits;
  limits.enabled = true;  // the replay saturates at the efforts even when the cost ignores them
  const JointLimits joint = joint_limits(model, limits, base + "scene.json: limits");
  const JointPath path = read_joint_path(base + "joints.csv", model.dof());

  DynamicsCheck check;
  check.replay = replay_dynamics(model, joint.effort, path.q, path.dt, settings);
  check.line = replay_line(model, check.replay);
  check.written = out.empty() ? base + "dynamics.csv" : out;
  write_file_atomically(check.written, dynamics_csv(model, check.replay));
  return check;
}

}  // namespace isoemp
