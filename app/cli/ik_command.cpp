#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "ik/ik_solver.h"
#include "kinematics/robot_model.h"
#include "number_list.h"

namespace isoemp::cli {

void add_ik_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("ik", "Inverse kinematics: joint values that reach a position or pose");
  struct Options {
    std::string urdf, position, rpy, seed, base, tip, method = "lm";
    IkOptions ik;
  };
  auto opt = std::make_shared<Options>();
  opt->ik.restarts = 20;
  cmd->add_option("urdf", opt->urdf, "URDF file of the robot")->required();
  cmd->add_option("--position", opt->position, "target position x,y,z [m] in the base frame")
      ->required();
  cmd->add_option("--rpy", opt->rpy,
                  "target orientation roll,pitch,yaw [rad] (URDF convention Rz*Ry*Rx); "
                  "given: full-pose IK, absent: position only");
  cmd->add_option("--seed", opt->seed, "start configuration q1,... (default: zeros, clamped)");
  cmd->add_option("--base", opt->base, "base link of the chain (default: the URDF root)");
  cmd->add_option("--tip", opt->tip, "tip link (default: the leaf ending the longest chain)");
  cmd->add_option("--method", opt->method,
                  "lm (ours, Levenberg-Marquardt), paper (Maeda et al. Algorithm 1), "
                  "kdl-nrjl or kdl-lma (orocos-kdl)")
      ->capture_default_str();
  cmd->add_option("--tolerance", opt->ik.tolerance, "stop when ||e|| is below this [m]")
      ->capture_default_str()
      ->check(finite_number())
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-iterations", opt->ik.max_iterations, "iteration cap per attempt")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--restarts", opt->ik.restarts, "random restarts after a failed attempt (lm)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--orientation-weight", opt->ik.orientation_weight,
                  "metres per radian of orientation error in pose mode")
      ->capture_default_str()
      ->check(finite_number())
      ->check(CLI::PositiveNumber);
  cmd->callback([opt] {
    const RobotModel model = RobotModel::from_urdf_file(opt->urdf, opt->base, opt->tip);
    const std::vector<double> p = parse_number_list(opt->position, "--position", 3);
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    IkOptions ik = opt->ik;
    ik.mode = IkMode::kPosition;
    if (!opt->rpy.empty()) {
      const std::vector<double> r = parse_number_list(opt->rpy, "--rpy", 3);
      target.linear() = (Eigen::AngleAxisd(r[2], Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(r[1], Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(r[0], Eigen::Vector3d::UnitX()))
                            .toRotationMatrix();
      ik.mode = IkMode::kPose;
    }
    Eigen::VectorXd seed = Eigen::VectorXd::Zero(model.dof());
    if (!opt->seed.empty()) {
      const std::vector<double> s = parse_number_list(opt->seed, "--seed");
      seed = Eigen::Map<const Eigen::VectorXd>(s.data(), s.size());
      model.check_configuration(seed, "--seed");
    }
    model.clamp(seed);
    const auto solver = make_ik_solver(ik_method_from_name(opt->method, "--method"), model, ik);
    const IkResult result = solver->solve(target, seed);
    nlohmann::json out;
    out["q"] = std::vector<double>(result.q.data(), result.q.data() + result.q.size());
    out["error"] = result.error_norm;
    out["iterations"] = result.iterations;
    out["converged"] = result.converged;
    std::cout << out.dump() << "\n";
  });
}

}  // namespace isoemp::cli
