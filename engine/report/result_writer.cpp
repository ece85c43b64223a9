#include "report/result_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/error.h"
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

// The delivered trajectory of a record: its own, or computed once here.
struct Delivered {
  std::optional<DeliveredTrajectory> own;
  const DeliveredTrajectory& d;
  explicit Delivered(const RunRecord& run)
      : own(run.delivered ? std::nullopt
                          : std::optional<DeliveredTrajectory>(deliver(run.problem, run.result))),
        d(run.delivered ? *run.delivered : *own) {}
};

json timing_json(const RobotModel& model, const DeliveredTrajectory& d) {
  const Retiming& r = d.timing;
  json binding = json::object();
  for (int j = 0; j < model.dof(); ++j) binding[model.joints()[j].name] = r.binding[j];
  binding["pace"] = r.pace_binding;
  json t = {{"mode", timing_mode_name(r.mode)},
            {"duration_s", r.duration},
            {"demonstrated_duration_s", r.demonstrated_duration},
            {"slowdown", r.slowdown()},
            {"time_optimal_s", r.time_optimal_duration},
            {"grid", r.grid},
            {"solve_seconds", r.solve_seconds},
            {"rate", 1.0 / r.dt},
            {"samples", d.samples()},
            {"unchanged", r.unchanged},
            {"binding", binding}};
  if (!d.infeasible.empty()) t["infeasible"] = d.infeasible;  // why no timing keeps the limits
  return t;
}

// summary.json's keys of the delivered timing: samples, dt, the search's own, timing, limits.
void set_delivery(json& j, const Problem& problem, const DeliveredTrajectory& delivered) {
  j["samples"] = delivered.samples();  // joints.csv's; the search's own are path.csv's
  j["dt"] = delivered.timing.dt;
  j["path_samples"] = problem.X_H.rows();
  j["path_dt"] = problem.dt;
  j["timing"] = timing_json(*problem.model, delivered);
  // Whether the delivered joint path keeps the robot's limits (docs "Limits and timing").
  const JointLimits& limits = problem.cost.joint_limits();
  if (limits.empty()) {
    j["limits"] = nullptr;
  } else {
    const LimitsVerdict v =
        limits_verdict(*problem.model, limits, delivered.timing.q, delivered.timing.dt);
    j["limits"] = {{"velocity_ratio", std_vector(v.velocity_ratio)},
                   {"acceleration_ratio", std_vector(v.acceleration_ratio)},
                   {"torque_ratio", std_vector(v.torque_ratio)},
                   {"executable", v.executable},
                   {"verdict", verdict_text(*problem.model, v)}};
    if (v.jerk_ratio.size()) j["limits"]["jerk_ratio"] = std_vector(v.jerk_ratio);
  }
}

std::string summary_text(const RunRecord& run, const DeliveredTrajectory& delivered) {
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
  set_delivery(j, run.problem, delivered);
  // Whether the robot's FK path passes each via-point (docs "Via-points"), and where each
  // falls on the delivered clock.
  const std::vector<ViaPoint>& vias = run.problem.cost.via_points();
  std::vector<double> delivered_time;
  for (const ViaPoint& via : vias)
    delivered_time.push_back(delivered.timing.clock.delivered_time(via.time));
  j["via_points"] = json::array();
  for (const ViaPointOutcome& o :
       via_point_outcomes(vias, *run.problem.model, result.q, run.problem.dt, delivered_time)) {
    json v = {{"time", o.time},
              {"delivered_time", o.delivered_time},
              {"miss_m", o.miss_m},
              {"met", o.met}};
    if (o.speed_reached) v["speed_reached"] = *o.speed_reached;
    j["via_points"].push_back(v);
  }
  return j.dump(2) + "\n";
}

// `t` (or `s`) and one column per joint.
// A clock column, one column per joint and the `extra` columns (T x their names), one row per
// sample of step dt.
std::string joints_text(const RobotModel& model, const char* clock, const Eigen::MatrixXd& q,
                        double dt, const std::vector<const char*>& extra_names = {},
                        const Eigen::MatrixXd& extra = Eigen::MatrixXd()) {
  std::ostringstream out;
  out << clock;
  for (const Joint& j : model.joints()) out << "," << j.name;
  for (const char* name : extra_names) out << "," << name;
  out << "\n";
  for (Eigen::Index t = 0; t < q.rows(); ++t) {
    out << number(t * dt);
    for (Eigen::Index i = 0; i < q.cols(); ++i) out << "," << number(q(t, i));
    for (Eigen::Index i = 0; i < extra.cols(); ++i) out << "," << number(extra(t, i));
    out << "\n";
  }
  return out.str();
}

}  // namespace

std::string summary_json(const RunRecord& run) {
  const Delivered delivered(run);
  return summary_text(run, delivered.d);
}

namespace {

std::string folder(const std::string& dir) {
  return dir.empty() || dir.back() == '/' ? dir : dir + "/";
}

// The search's path on the demonstration's clock, with X_W and e: what `isoemp retime` and
// `isoemp render --result` read back.
std::string path_text(const Problem& p, const Snapshot& result) {
  Eigen::MatrixXd where(result.q.rows(), 4);
  where << result.X_W.leftCols(3), result.e;
  return joints_text(*p.model, "s", result.q, p.dt, {"x", "y", "z", "e"}, where);
}

// Per delivered sample: times, the demonstration in W, X_W, the FK path, e and the clearance.
std::string trajectory_text(const Problem& p, const Snapshot& result,
                            const DeliveredTrajectory& d) {
  std::ostringstream trajectory;
  // Clearance per step: of the end-effector path, or in arm mode of the nearest link (named).
  const CollisionWorld& world = p.cost.world();
  const bool arm = p.cost.collision().mode == CollisionSettings::Mode::kArm;
  trajectory << "t,s,demo_x,demo_y,demo_z,x,y,z,fk_x,fk_y,fk_z,e,clearance,closest\n";
  std::vector<CollisionWorld::LinkClearance> clearances;
  KinematicsWorkspace ws(*p.model);
  for (int t = 0; t < d.samples(); ++t) {
    const Eigen::Vector3d demo_W = result.T_WD * Eigen::Vector3d(d.X_H.row(t).transpose());
    forward_kinematics(*p.model, d.timing.q.row(t).transpose(), ws);
    trajectory << number(t * d.timing.dt) << "," << number(d.timing.s[t]);
    for (const Eigen::Vector3d& v : {demo_W, Eigen::Vector3d(d.X_W.row(t).transpose()),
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
      clearance = world.point_distance(d.X_W.row(t).transpose()).distance;
      closest = "path";
    }
    trajectory << "," << number(d.e[t]) << ","
               << (std::isinf(clearance) ? "inf" : number(clearance)) << ","
               << (std::isinf(clearance) ? "" : closest) << "\n";
  }
  return trajectory.str();
}

// joints.csv, trajectory.csv and joint_trajectory.yaml: the delivered samples.
void write_delivered_files(const std::string& base, const Problem& p, const Snapshot& result,
                           const DeliveredTrajectory& d) {
  write_file_atomically(base + "joints.csv", joints_text(*p.model, "t", d.timing.q, d.timing.dt));
  write_file_atomically(base + "trajectory.csv", trajectory_text(p, result, d));
  // The same joint path with its rates as ROS takes it (docs/ros-export.md).
  write_file_atomically(
      base + "joint_trajectory.yaml",
      ros_joint_trajectory_yaml(result_joint_trajectory(*p.model, d.timing.q, d.timing.dt)));
}

// The inputs used, with file paths made absolute so that the copy works from there.
std::string used_scene_text(const Scene& scene) {
  Scene used = scene;
  used.robot.urdf = std::filesystem::absolute(scene.resolve(scene.robot.urdf)).string();
  used.demonstration.file =
      std::filesystem::absolute(scene.resolve(scene.demonstration.file)).string();
  for (Obstacle& o : used.obstacles) {
    if (o.type == Obstacle::Type::kMesh)
      o.mesh = std::filesystem::absolute(scene.resolve(o.mesh)).string();
  }
  used.path.clear();
  return scene_to_json(used);
}

}  // namespace

void write_results(const std::string& dir, const RunRecord& run) {
  const Problem& p = run.problem;
  const Delivered delivered(run);
  std::ostringstream costs;
  costs << "update,total,ik,dissimilarity,collision,via_point,joint_acceleration,limits,seconds\n";
  for (const auto& s : run.history) {
    const CostBreakdown& c = s->cost;
    costs << s->update << "," << number(c.total) << "," << number(c.ik) << ","
          << number(c.dissimilarity) << "," << number(c.collision) << "," << number(c.via_point)
          << "," << number(c.joint_acceleration) << "," << number(c.limits) << ","
          << number(s->seconds) << "\n";
  }
  const std::string base = folder(dir);
  write_delivered_files(base, p, run.result, delivered.d);
  write_file_atomically(base + "path.csv", path_text(p, run.result));
  write_file_atomically(base + "costs.csv", costs.str());
  write_file_atomically(base + "scene.json", used_scene_text(run.scene));
  write_file_atomically(base + "summary.json", summary_text(run, delivered.d));  // last
}

void write_retimed_results(const std::string& dir, const std::string& summary_in,
                           const Scene& scene, const Problem& problem, const Snapshot& result,
                           const DeliveredTrajectory& delivered) {
  json j;
  try {
    j = json::parse(summary_in);
  } catch (const json::exception& e) {
    throw Error("summary.json: not a summary written by isoemp run (" + std::string(e.what()) +
                ")");
  }
  set_delivery(j, problem, delivered);
  const std::string base = folder(dir);
  write_delivered_files(base, problem, result, delivered);
  write_file_atomically(base + "path.csv", path_text(problem, result));
  write_file_atomically(base + "scene.json", used_scene_text(scene));
  write_file_atomically(base + "summary.json", j.dump(2) + "\n");  // last
}

}  // namespace isoemp
