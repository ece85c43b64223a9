#include "experiment/experiment.h"

#include <filesystem>

#include "common/error.h"
#include "experiment/experiment_list.h"

namespace isoemp {

std::vector<std::string> experiment_names() {
  return {"letter-a", "golf-scale", "robots", "speeds", "updaters"};
}

std::string run_experiment(const std::string& name, const ExperimentOptions& options) {
  ExperimentContext context{options};
  if (context.options.out.empty()) context.options.out = "results/experiment_" + name;
  using Run = std::string (*)(const ExperimentContext&);
  Run run = nullptr;
  if (name == "letter-a") run = run_letter_a_experiment;
  if (name == "golf-scale") run = run_golf_scale_experiment;
  if (name == "robots") run = run_robots_experiment;
  if (name == "speeds") run = run_speeds_experiment;
  if (name == "updaters") run = run_updaters_experiment;
  if (!run) {
    std::string known;
    for (const std::string& n : experiment_names()) known += (known.empty() ? "" : ", ") + n;
    throw Error("experiment: unknown name '" + name + "' (expected one of " + known + ")");
  }
  std::filesystem::create_directories(context.options.out);
  return run(context);
}

}  // namespace isoemp
