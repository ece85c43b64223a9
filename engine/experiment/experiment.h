#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace isoemp {

// The options of `isoemp experiment`: where to write, the assets, the seed and the budget.
struct ExperimentOptions {
  std::string out;     // folder for tables, figures, report.md and results.json
  std::string assets;  // the shipped assets folder (scenes/, robots/, demos/)
  std::uint64_t seed = 1;
  bool quick = false;    // few updates and placements: a smoke test, not the paper's figures
  bool pictures = true;  // solution snapshots through the renderer
  int threads = 0;       // <= 0: one per core
  int seeds = 0;         // updaters: seeds per scene and method (<= 0: 10, or 2 when quick)
};

// The experiments by name: the paper's letter-a, golf-scale, robots, speeds, and updaters.
std::vector<std::string> experiment_names();

// Runs one experiment, writes its files into options.out and returns the short table it
// prints. Throws Error for an unknown name or a missing tool (gnuplot).
std::string run_experiment(const std::string& name, const ExperimentOptions& options);

}  // namespace isoemp
