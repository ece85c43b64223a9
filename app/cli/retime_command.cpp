// isoemp retime: a result folder's path, or a joint path from anywhere, timed anew within the
// robot's limits (engine/timing).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "common/error.h"
#include "common/text_file.h"
#include "number_list.h"
#include "report/atomic_file.h"
#include "report/delivered_trajectory.h"
#include "report/joint_path_csv.h"
#include "report/output_folder.h"
#include "report/result_reader.h"
#include "report/result_writer.h"
#include "report/trajectory_export.h"
#include "scene/problem_builder.h"
#include "scene/scene.h"

namespace isoemp::cli {
namespace {

TimingMode parse_mode(const std::string& mode) {
  if (mode == "follow") return TimingMode::kFollow;
  if (mode == "fastest") return TimingMode::kFastest;
  if (mode == "fixed") return TimingMode::kFixed;
  throw Error("--mode: expected follow, fastest or fixed, got '" + mode + "'");
}

std::string file_text(const std::string& path) {
  return read_file_text(path, "(not a results folder of isoemp run?)");
}

}  // namespace

void add_retime_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "retime", "Time a result's joint path (or a joint CSV) anew within the robot's limits");
  struct Options {
    std::string dir, joints, urdf, base, tip, out, mode, acceleration;
    int grid = 0;
    double rate = 0.0, velocity_scale = 0.0, jerk = 0.0;
    bool no_torque = false;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("result", opt->dir, "results folder of isoemp run");
  cmd->add_option(
      "--joints", opt->joints,
      "a joint path CSV instead: t, then one column per joint of --urdf (default: none)");
  cmd->add_option("--urdf", opt->urdf, "the robot of --joints (default: none)");
  cmd->add_option("--base", opt->base, "base link of --urdf's chain (default: its root)");
  cmd->add_option("--tip", opt->tip, "tip link of --urdf's chain (default: the longest chain's)");
  cmd->add_option("--mode", opt->mode,
                  "follow (its own pace, slowed where a limit binds), fastest or fixed "
                  "(default: the scene's timing.mode; follow for --joints)");
  cmd->add_option("--grid", opt->grid, "grid intervals (default: max(1000, 2 (T - 1)))")
      ->check(CLI::Range(10, 1000000));
  cmd->add_option("--rate", opt->rate, "delivered sample rate in Hz (default: the path's own)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--velocity-scale", opt->velocity_scale,
                  "fraction of the URDF velocity limits to keep (default: the scene's, or 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--acceleration", opt->acceleration,
                  "for --joints: an acceleration limit in rad/s^2 for every joint, or none "
                  "(default: 5 x the velocity limit)");
  cmd->add_option("--jerk", opt->jerk,
                  "a jerk limit in rad/s^3 for every joint (default: the scene's limits.jerk, "
                  "or none)")
      ->check(CLI::PositiveNumber & finite_number());
  cmd->add_flag("--no-torque", opt->no_torque,
                "leave the torque constraints out (default: the scene's timing.torque, or in)");
  cmd->add_option("--out", opt->out,
                  "results folder to write (default: RESULT itself); for --joints the CSV to "
                  "write (default: <joints>_retimed.csv)");
  cmd->footer(
      "Example: isoemp retime results/golf_lwr4 --mode fastest --out results/golf_fast\n"
      "         isoemp retime --joints path.csv --urdf robots/lwr4.urdf --mode fastest");
  cmd->callback([opt] {
    if (opt->joints.empty() == opt->dir.empty())
      throw Error("retime: expected a results folder or --joints PATH.csv (one of them)");
    if (!opt->joints.empty()) {
      if (opt->urdf.empty()) throw Error("--joints: expected --urdf ROBOT.urdf with it");
      const RobotModel model = RobotModel::from_urdf_file(opt->urdf, opt->base, opt->tip);
      LimitSettings settings;
      if (opt->velocity_scale > 0.0) settings.velocity_scale = opt->velocity_scale;
      if (opt->jerk > 0.0) settings.jerk = {opt->jerk};
      if (opt->acceleration == "none") {
        settings.acceleration_none = true;
      } else if (!opt->acceleration.empty()) {
        try {
          size_t used = 0;
          settings.acceleration = {std::stod(opt->acceleration, &used)};
          if (used != opt->acceleration.size() || !(settings.acceleration[0] > 0.0) ||
              !std::isfinite(settings.acceleration[0]))
            throw std::invalid_argument(opt->acceleration);
        } catch (const std::exception&) {
          throw Error("--acceleration: expected a number > 0 or none, got '" + opt->acceleration +
                      "'");
        }
      }
      const JointLimits limits = joint_limits(model, settings, "retime: limits");
      TimingSettings timing;
      if (!opt->mode.empty()) timing.mode = parse_mode(opt->mode);
      timing.grid = opt->grid;
      timing.rate = opt->rate;
      timing.torque = !opt->no_torque;
      const TimedJointPath path = read_joint_path_csv(opt->joints, model);
      double dt = 0.0;
      const Eigen::MatrixXd q = path.uniform(dt);
      const std::filesystem::path in(opt->joints);
      const std::string out =
          opt->out.empty() ? (in.parent_path() / (in.stem().string() + "_retimed.csv")).string()
                           : opt->out;
      check_output_file(out, "--out");
      const Retiming r = retime(q, dt, model, limits, timing);
      write_file_atomically(out, trajectory_text(result_joint_trajectory(model, r.q, r.dt),
                                                 TrajectoryFormat::kCsvRadians));
      DeliveredTrajectory shown;
      shown.timing = r;
      std::printf("retime: %s; %s\n", timing_line(shown).c_str(), out.c_str());
      return;
    }
    const std::string base = opt->dir.back() == '/' ? opt->dir : opt->dir + "/";
    Scene scene = load_scene(base + "scene.json");
    if (!opt->mode.empty()) scene.timing.mode = parse_mode(opt->mode);
    if (opt->grid > 0) scene.timing.grid = opt->grid;
    if (opt->rate > 0.0) scene.timing.rate = opt->rate;
    if (opt->no_torque) scene.timing.torque = false;
    if (opt->velocity_scale > 0.0) scene.limits.velocity_scale = opt->velocity_scale;
    if (opt->jerk > 0.0) scene.limits.jerk = {opt->jerk};
    const std::string summary = file_text(base + "summary.json");
    const auto problem = build_problem(scene);
    const Snapshot result = read_results(opt->dir, *problem);
    const std::string out = opt->out.empty() ? opt->dir : opt->out;
    const OutputFolderLock lock(out);
    const DeliveredTrajectory delivered = deliver(*problem, result);
    if (!delivered.infeasible.empty()) throw Error(delivered.infeasible);
    if (std::filesystem::absolute(out) != std::filesystem::absolute(opt->dir)) {
      write_file_atomically(out + "/costs.csv", file_text(base + "costs.csv"));
    }
    write_retimed_results(out, summary, scene, *problem, result, delivered);
    std::printf("retime: %s; results in %s/\n", timing_line(delivered).c_str(), out.c_str());
  });
}

}  // namespace isoemp::cli
