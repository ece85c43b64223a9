// isoemp check: a result replayed with the robot's dynamics in Bullet (dynamics.csv).
#include <cstdio>

#include "commands.h"
#include "report/dynamics_check.h"

namespace isoemp::cli {

void check_dynamics_of(const std::string& dir, double rate, const std::string& out) {
  ReplaySettings settings;
  settings.rate = rate;
  const DynamicsCheck check = check_dynamics(dir, settings, out);
  std::printf("%s; %s\n", check.line.c_str(), check.written.c_str());
}

void add_check_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "check", "Replay a result with the robot's dynamics (Bullet) and write dynamics.csv");
  struct Options {
    std::string dir, out;
    double rate = 1000.0;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("result", opt->dir, "results folder of isoemp run")->required();
  cmd->add_option("--rate", opt->rate, "simulation and control rate in Hz (default 1000)")
      ->check(CLI::Range(1.0, 1e6));
  cmd->add_option("--out", opt->out, "where to write the replay (default RESULT/dynamics.csv)");
  cmd->callback([opt] { check_dynamics_of(opt->dir, opt->rate, opt->out); });
}

}  // namespace isoemp::cli
