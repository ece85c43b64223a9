#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/robot_model.h"
#include "number_list.h"

namespace isoemp::cli {

void add_fk_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("fk", "Forward kinematics: print the tip pose for joint values");
  struct Options {
    std::string urdf, q, base, tip;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("urdf", opt->urdf, "URDF file of the robot")->required();
  cmd->add_option("--q", opt->q, "joint values q1,q2,... [rad or m] in chain order")->required();
  cmd->add_option("--base", opt->base, "base link of the chain (default: the URDF root)");
  cmd->add_option("--tip", opt->tip, "tip link (default: the leaf ending the longest chain)");
  cmd->callback([opt] {
    const RobotModel model = RobotModel::from_urdf_file(opt->urdf, opt->base, opt->tip);
    const std::vector<double> values = parse_number_list(opt->q, "--q");
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(values.data(), values.size());
    model.check_configuration(q, "--q");
    const Eigen::Isometry3d pose = end_pose(model, q);
    nlohmann::json out;
    out["position"] = {pose.translation().x(), pose.translation().y(), pose.translation().z()};
    out["rotation"] = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) {
      out["rotation"].push_back({pose.linear()(r, 0), pose.linear()(r, 1), pose.linear()(r, 2)});
    }
    std::cout << out.dump() << "\n";
  });
}

}  // namespace isoemp::cli
