// isoemp export: a result's joint path for a robot stack (ROS JointTrajectory YAML, CSV).
#include <cstdio>
#include <optional>

#include "commands.h"
#include "report/trajectory_export.h"

namespace isoemp::cli {

void add_export_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export", "Write a result's joint trajectory as ROS YAML or CSV, optionally resampled");
  struct Options {
    std::string dir, format = "ros-yaml", out;
    double rate = 0.0;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("result", opt->dir, "results folder of isoemp run")->required();
  cmd->add_option("--format", opt->format,
                  "ros-yaml (trajectory_msgs/JointTrajectory), csv-rad or csv-deg")
      ->capture_default_str();
  cmd->add_option("--rate", opt->rate,
                  "resample (cubic, end points kept) to this rate in Hz (default: the result's "
                  "own samples)");
  cmd->add_option("--out", opt->out,
                  "file to write (default RESULT/joint_trajectory.yaml, joints_rad.csv or "
                  "joints_deg.csv, _<rate>hz added when resampled)");
  cmd->footer("Example: isoemp export results/golf_lwr4 --format ros-yaml --rate 250");
  cmd->callback([opt, cmd] {
    const TrajectoryFormat format = parse_trajectory_format(opt->format);
    std::optional<double> rate;
    if (cmd->count("--rate") > 0) rate = opt->rate;
    const TrajectoryExport e = export_trajectory(opt->dir, format, rate, opt->out);
    std::printf("export: %d samples at %g Hz; %s\n", e.samples, e.rate, e.written.c_str());
  });
}

}  // namespace isoemp::cli
