#include "report/trajectory_export.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "common/error.h"
#include "policy/location_transform.h"
#include "report/atomic_file.h"
#include "report/result_reader.h"
#include "report/ros_joint_trajectory.h"
#include "scene/scene.h"

namespace isoemp {

TrajectoryFormat parse_trajectory_format(const std::string& name) {
  if (name == "ros-yaml") return TrajectoryFormat::kRosYaml;
  if (name == "csv-rad") return TrajectoryFormat::kCsvRadians;
  if (name == "csv-deg") return TrajectoryFormat::kCsvDegrees;
  throw Error("--format: expected ros-yaml, csv-rad or csv-deg, got '" + name + "'");
}

JointTrajectory result_joint_trajectory(const RobotModel& model, const Eigen::MatrixXd& q,
                                        double dt) {
  std::vector<std::string> names;
  std::vector<bool> revolute;
  for (const Joint& j : model.joints()) {
    names.push_back(j.mimics.empty() ? j.name : j.mimics);
    revolute.push_back(j.is_revolute());
  }
  return make_joint_trajectory(names, revolute, q, dt);
}

std::string trajectory_text(const JointTrajectory& tr, TrajectoryFormat format) {
  if (format == TrajectoryFormat::kRosYaml) return ros_joint_trajectory_yaml(tr);
  const double degree = 180.0 / M_PI;
  std::ostringstream out;
  out << "t";
  for (const std::string& name : tr.joint_names) out << "," << name;
  out << "\n";
  char buffer[32];
  for (Eigen::Index t = 0; t < tr.positions.rows(); ++t) {
    std::snprintf(buffer, sizeof buffer, "%.17g", tr.time_from_start[t]);
    out << buffer;
    for (Eigen::Index j = 0; j < tr.positions.cols(); ++j) {
      const bool degrees = format == TrajectoryFormat::kCsvDegrees && tr.revolute[j];
      std::snprintf(buffer, sizeof buffer, "%.17g", tr.positions(t, j) * (degrees ? degree : 1));
      out << "," << buffer;
    }
    out << "\n";
  }
  return out.str();
}

TrajectoryExport export_trajectory(const std::string& dir, TrajectoryFormat format,
                                   std::optional<double> rate, const std::string& out) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) throw Error(dir + ": not a results folder (no such folder)");
  const std::string base = (fs::path(dir) / "").string();
  for (const char* file : {"joints.csv", "scene.json"}) {
    if (!fs::exists(base + file)) {
      throw Error(base + file + ": missing (not a results folder of isoemp run?)");
    }
  }
  const Scene scene = load_scene(base + "scene.json");
  const RobotModel model = RobotModel::from_urdf_file(scene.resolve(scene.robot.urdf),
                                                      scene.robot.base_link, scene.robot.tip_link);
  const JointPath path = read_joint_path(base + "joints.csv", model.dof());
  JointTrajectory tr = result_joint_trajectory(model, path.q, path.dt);
  if (rate) tr = resample_joint_trajectory(tr, *rate);

  TrajectoryExport e;
  e.samples = static_cast<int>(tr.positions.rows());
  e.rate = 1.0 / tr.dt;
  e.written = out;
  if (e.written.empty()) {
    std::string suffix;
    if (rate) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "_%ghz", *rate);
      suffix = buffer;
    }
    e.written = base + (format == TrajectoryFormat::kRosYaml ? "joint_trajectory" + suffix + ".yaml"
                        : format == TrajectoryFormat::kCsvRadians ? "joints_rad" + suffix + ".csv"
                                                                  : "joints_deg" + suffix + ".csv");
  }
  write_file_atomically(e.written, trajectory_text(tr, format));
  return e;
}

}  // namespace isoemp
