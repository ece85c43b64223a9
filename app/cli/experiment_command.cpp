// isoemp experiment: the paper's experiments, one command each (the logic is in the engine).
#include <cstdio>

#include "commands.h"
#include "experiment/experiment.h"
#include "shipped_assets.h"

namespace isoemp::cli {

void add_experiment_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "experiment",
      "Run an experiment: the paper's letter-a, golf-scale, robots, speeds, or updaters");
  auto opt = std::make_shared<ExperimentOptions>();
  auto name = std::make_shared<std::string>();
  opt->assets = shipped_assets_dir();
  cmd->add_option("name", *name, "letter-a | golf-scale | robots | speeds | updaters")->required();
  cmd->add_option("--out", opt->out, "results folder (default: results/experiment_<name>/)");
  cmd->add_option("--seed", opt->seed, "random seed (default 1)");
  cmd->add_option("--seeds", opt->seeds, "updaters: seeds per scene and method (default 10)")
      ->check(CLI::Range(1, 1000));
  cmd->add_flag("--quick", opt->quick, "few updates and placements (a smoke test)");
  cmd->add_option("--threads", opt->threads, "worker threads (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--assets", opt->assets,
                  "the shipped assets folder (default: beside the executable, ../share/isoemp)");
  cmd->add_flag("!--no-pictures", opt->pictures, "skip the solution snapshots (renderer)");
  cmd->callback([opt, name] {
    const std::string table = run_experiment(*name, *opt);
    std::fputs(table.c_str(), stdout);
    std::printf("report in %s/report.md\n",
                opt->out.empty() ? ("results/experiment_" + *name).c_str() : opt->out.c_str());
  });
}

}  // namespace isoemp::cli
