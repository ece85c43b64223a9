#pragma once

#include <string>

#include "experiment/experiment_context.h"

namespace isoemp {

// One per file; each writes its tables, figures, report.md and results.json and returns the
// short table it prints.
std::string run_letter_a_experiment(const ExperimentContext& context);
std::string run_golf_scale_experiment(const ExperimentContext& context);
std::string run_robots_experiment(const ExperimentContext& context);
std::string run_speeds_experiment(const ExperimentContext& context);
std::string run_updaters_experiment(const ExperimentContext& context);

}  // namespace isoemp
