#pragma once

#include <string>

#include "experiment/experiment_context.h"

namespace isoemp {

// One per file; each writes its tables, figures, report.md and results.json and returns the
// short table it prints.
std::string run_letter_a_experiment(const ExperimentContext& context);
// The paper's Fig. 8: the golf swing at a larger scale on the IRB 140 for three weights v1.
std::string run_golf_scale_experiment(const ExperimentContext& context);
// The paper's Fig. 9: the same swing on the SCARA, the IRB 140 and the LWR 4+.
std::string run_robots_experiment(const ExperimentContext& context);
// The paper's Fig. 11: golf_lwr4 with the location alone, then slower and faster at the ball.
std::string run_speeds_experiment(const ExperimentContext& context);
// REPS, PI^2 and CMA-ES variants over three scenes and several seeds.
std::string run_updaters_experiment(const ExperimentContext& context);

}  // namespace isoemp
