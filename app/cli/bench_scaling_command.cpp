// isoemp bench scaling: how the search's time grows with T, N, the roll-outs and the robot.
#include <cstdio>

#include "commands.h"
#include "experiment/scaling_study.h"
#include "shipped_assets.h"

namespace isoemp::cli {

void add_bench_scaling_command(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "scaling",
      "Times the golf_lwr4 search (a few updates) while T (90..1440, resampled), the basis N "
      "(10..80), the roll-outs (10..120) or the robot varies; prints a table and the fitted "
      "exponents (time ~ x^k). Last line: exponents (time ~ x^k) T=<k> N=<k> rollouts=<k>");
  auto opt = std::make_shared<ScalingOptions>();
  opt->assets = shipped_assets_dir();
  opt->out = ".";
  cmd->add_option("--out", opt->out, "folder for scaling.csv and scaling.png")
      ->capture_default_str();
  cmd->add_option("--updates", opt->updates, "updates per timed search")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--repeats", opt->repeats, "searches per point (the median is kept)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  cmd->add_option("--threads", opt->threads, "worker threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_option("--assets", opt->assets,
                  "the shipped assets folder (default: beside the executable, ../share/isoemp)");
  cmd->add_flag("--quick", opt->quick, "two points per sweep, one repeat (a smoke test)");
  cmd->callback([opt] {
    const ScalingStudy study = run_scaling_study(*opt);
    std::fputs(study.table.c_str(), stdout);
  });
}

}  // namespace isoemp::cli
