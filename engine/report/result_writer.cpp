#include "report/result_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cost/via_point_outcome.h"
#include "dynamics/limits_verdict.h"
#include "kinematics/forward_kinematics.h"
#include "report/atomic_file.h"
#include "report/ros_joint_trajectory.h"
#include "report/trajectory_export.h"

namespace isoemp {
namespace {

using json = nlohmann::json;

json breakdown_json(const CostBreakdown& c) {
  return {{"total", c.total},
          {"ik", c.ik},
          {"dissimilarity", c.dissimilarity},
          {"collision", c.collision},
          {"via_point", c.via_point},
          {"joint_acceleration", c.joint_acceleration},
          {"limits", c.limits}};
}

std::vector<double> std_vector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

const char* method_name(UpdaterMethod m) {
  return m == UpdaterMethod::kPi2 ? "pi2" : m == UpdaterMethod::kCmaes ? "cma-es" : "reps";
}

// Shortest text that reads back to the same double.
std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace

std::string summary_json(const RunRecord& run) {
  const Snapshot& first = *run.history.front();
  const Snapshot& last = *run.history.back();
  const Snapshot& result = run.result;
  const OptimizerSettings& o = run.problem.optimizer;
  json j;
  j["scene"] = run.scene.name;
  j["initial"] = breakdown_json(first.cost);
  j["result"] = breakdown_json(result.cost);  // what joints.csv and trajectory.csv hold
  j["result_update"] = result.update;
  j["deliver"] = o.deliver == Delivery::kBest ? "best" : "last";
  j["final"] = breakdown_json(last.cost);  // the last clean roll-out
  const auto best =
      std::min_element(run.history.begin(), run.history.end(),
                       [](const auto& a, const auto& b) { return a->cost.total < b->cost.total; });
  j["best"] = breakdown_json((*best)->cost);
  j["best_update"] = (*best)->update;
  j["updates"] = last.update;
  j["seconds"] = run.seconds;
  j["converged"] = last.converged;  // ended before its update budget (success or tolerance)
  j["success"] = last.success;
  j["method"] = method_name(o.method);
  j["T_WD"] = json::array();
  for (int r = 0; r < 4; ++r) {
    j["T_WD"].push_back({result.T_WD.matrix()(r, 0), result.T_WD.matrix()(r, 1),
                         result.T_WD.matrix()(r, 2), result.T_WD.matrix()(r, 3)});
  }
  j["theta_L"] = std::vector<double>(result.theta.theta_L.data(), result.theta.theta_L.data() + 6);
  j["mean_ik_error_m"] = result.e.mean();
  j["max_ik_error_m"] = result.e.maxCoeff();
  j["mean_deviation_m"] = (run.problem.X_H - result.X_D).rowwise().norm().mean();
  j["seed"] = o.seed;
  j["samples"] = result.X_W.rows();
  j["dt"] = run.problem.dt;
  // Whether the delivered joint path keeps the robot's limits (README "Limits").
  const JointLimits& limits = run.problem.cost.joint_limits();
  if (limits.empty()) {
    j["limits"] = nullptr;
  } else {
    const LimitsVerdict v = limits_verdict(*run.problem.model, limits, result.q, run.problem.dt);
    j["limits"] = {{"velocity_ratio", std_vector(v.velocity_ratio)},
                   {"acceleration_ratio", std_vector(v.acceleration_ratio)},
                   {"torque_ratio", std_vector(v.torque_ratio)},
                   {"executable", v.executable},
                   {"verdict", verdict_text(*run.problem.model, v)}};
  }
  // Whether the robot's FK path passes each via-point (README "Via-points"), at its time on
  // the delivered clock (the search's: {} until a timing retimes the result).
  j["via_points"] = json::array();
  for (const ViaPointOutcome& o : via_point_outcomes(
           run.problem.cost.via_points(), *run.problem.model, result.q, run.problem.dt, {})) {
    json v = {{"time", o.time},
              {"delivered_time", o.delivered_time},
              {"miss_m", o.miss_m},
              {"met", o.met}};
    if (o.speed_reached) v["speed_reached"] = *o.speed_reached;
    j["via_points"].push_back(v);
  }
  return j.dump(2) + "\n";
}

void write_results(const std::string& dir, const RunRecord& run) {
  const Snapshot& last = run.result;
  const Problem& p = run.problem;
  const int T = static_cast<int>(last.X_W.rows());
  const int n = p.model->dof();

  std::ostringstream joints;
  joints << "t";
  for (const Joint& j : p.model->joints()) joints << "," << j.name;
  joints << "\n";
  for (int t = 0; t < T; ++t) {
    joints << number(t * p.dt);
    for (int i = 0; i < n; ++i) joints << "," << number(last.q(t, i));
    joints << "\n";
  }

  std::ostringstream trajectory;
  // Clearance per step: of the end-effector path, or in arm mode of the nearest link (named).
  const CollisionWorld& world = p.cost.world();
  const bool arm = p.cost.collision().mode == CollisionSettings::Mode::kArm;
  trajectory << "t,demo_x,demo_y,demo_z,x,y,z,fk_x,fk_y,fk_z,e,clearance,closest\n";
  std::vector<CollisionWorld::LinkClearance> clearances;
  KinematicsWorkspace ws(*p.model);
  for (int t = 0; t < T; ++t) {
    const Eigen::Vector3d demo_W = last.T_WD * Eigen::Vector3d(p.X_H.row(t).transpose());
    forward_kinematics(*p.model, last.q.row(t).transpose(), ws);
    trajectory << number(t * p.dt);
    for (const Eigen::Vector3d& v : {demo_W, Eigen::Vector3d(last.X_W.row(t).transpose()),
                                     Eigen::Vector3d(ws.end.translation())}) {
      trajectory << "," << number(v.x()) << "," << number(v.y()) << "," << number(v.z());
    }
    double clearance = std::numeric_limits<double>::infinity();
    std::string closest = "";
    if (arm) {
      world.link_clearances(ws, std::numeric_limits<double>::infinity(), clearances);
      for (size_t l = 0; l < clearances.size(); ++l) {
        if (clearances[l].distance < clearance) {
          clearance = clearances[l].distance;
          closest = p.model->links()[l].name;
        }
      }
    } else {
      clearance = world.point_distance(last.X_W.row(t).transpose()).distance;
      closest = "path";
    }
    trajectory << "," << number(last.e[t]) << ","
               << (std::isinf(clearance) ? "inf" : number(clearance)) << ","
               << (std::isinf(clearance) ? "" : closest) << "\n";
  }

  std::ostringstream costs;
  costs << "update,total,ik,dissimilarity,collision,via_point,joint_acceleration,limits,seconds\n";
  for (const auto& s : run.history) {
    const CostBreakdown& c = s->cost;
    costs << s->update << "," << number(c.total) << "," << number(c.ik) << ","
          << number(c.dissimilarity) << "," << number(c.collision) << "," << number(c.via_point)
          << "," << number(c.joint_acceleration) << "," << number(c.limits) << ","
          << number(s->seconds) << "\n";
  }

  const std::string base = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  write_file_atomically(base + "joints.csv", joints.str());
  write_file_atomically(base + "trajectory.csv", trajectory.str());
  write_file_atomically(base + "costs.csv", costs.str());
  // The same joint path with its rates as ROS takes it (README "ROS").
  write_file_atomically(base + "joint_trajectory.yaml",
                        ros_joint_trajectory_yaml(result_joint_trajectory(*p.model, last.q, p.dt)));
  // The inputs used, with file paths made absolute so that the copy works from here.
  Scene used = run.scene;
  used.robot.urdf = std::filesystem::absolute(run.scene.resolve(run.scene.robot.urdf)).string();
  used.demonstration.file =
      std::filesystem::absolute(run.scene.resolve(run.scene.demonstration.file)).string();
  for (Obstacle& o : used.obstacles) {
    if (o.type == Obstacle::Type::kMesh)
      o.mesh = std::filesystem::absolute(run.scene.resolve(o.mesh)).string();
  }
  used.path.clear();
  write_file_atomically(base + "scene.json", scene_to_json(used));
  write_file_atomically(base + "summary.json", summary_json(run));  // last: marks a complete set
}

}  // namespace isoemp
