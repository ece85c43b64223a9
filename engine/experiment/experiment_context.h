#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "experiment/experiment.h"
#include "optim/problem.h"
#include "optim/snapshot.h"
#include "scene/scene.h"

namespace isoemp {

// What every experiment needs: where to write, the shipped scenes, the ISOEMP runs.
struct ExperimentContext {
  ExperimentOptions options;

  // A shipped scene (assets/scenes/FILE) with the experiment's seed, searched as the paper's
  // Algorithm 2 verbatim (paper_search): the paper's experiments compare with its figures.
  Scene scene(const std::string& file) const;
  // Writes out/NAME atomically.
  void write(const std::string& name, const std::string& content) const;
  // out/NAME.png: the snapshot drawn by the renderer (skipped without pictures), by a camera
  // at this elevation [rad] that frames the whole motion.
  void picture(const Problem& problem, const Snapshot& snapshot, const std::string& name,
               double elevation = 0.45) const;
  std::string path(const std::string& name) const { return options.out + "/" + name; }
};

// The paper's search: REPS over a fixed exploration covariance (no decay, no adaptation),
// delivering the last clean roll-out, for the full update budget.
void paper_search(OptimizerSettings& settings);
// One line for report.md saying so.
extern const char* const kPaperSearchNote;

// The paper's reach-against-shape studies (golf-scale, robots) are kinematic: the swing at
// scale (1.2, 1.2, 0.4), no obstacles or via-point, w = 100, shape noise 0.05 m, and the
// limits term off (at the scenes' time scales that swing is too fast for every arm, so v4
// would outweigh reach and shape alike).
void kinematic_study(Scene& scene);
// One line for report.md saying so.
extern const char* const kKinematicStudyNote;

// One ISOEMP search of an experiment: its problem, every update's snapshot and the delivered one.
struct IsoempRun {
  std::shared_ptr<Problem> problem;
  std::vector<std::shared_ptr<const Snapshot>> history;
  std::shared_ptr<const Snapshot> result;  // what the search delivered
};
// Builds the scene's problem and runs its search on `threads` worker threads.
IsoempRun run_isoemp(const Scene& scene, int threads);
// The same for a problem an experiment has adjusted after building it from a scene.
IsoempRun run_isoemp(std::shared_ptr<Problem> problem, int threads);

// What the paper's Figs. 8 and 9 compare over a series of runs: the final IK cost (and it
// normalized to the largest), the mean deviation from the demonstration, the mean IK error.
struct IkDeviationSeries {
  std::vector<double> ik, deviation_cm, mean_ik_error_m;
  void add(const IsoempRun& run);
  std::vector<double> ik_normalized() const;
};

// What golf-scale (Fig. 8) and robots (Fig. 9) both report beside the paper's figures, one
// case per label. compare_with_paper writes out/CSV_NAME (first column `label_column`) and
// the two bar charts (plot_paper_bars, bars under `bar_labels`).
struct PaperComparison {
  std::string markdown_rows;  // "| label | IK normalized | paper | deviation [cm] | paper | ..."
  // results.json keys: ik_normalized, deviation_cm, ik_cost, mean_ik_error_m, paper_*.
  std::vector<std::pair<std::string, std::vector<double>>> results;
};
// Writes the comparison's CSV and bar charts into cx's folder and returns its report rows and keys.
PaperComparison compare_with_paper(const ExperimentContext& cx, const IkDeviationSeries& series,
                                   const std::vector<std::string>& labels,
                                   const std::vector<std::string>& bar_labels,
                                   const std::vector<double>& paper_ik,
                                   const std::vector<double>& paper_dev,
                                   const std::string& csv_name, const std::string& label_column,
                                   const std::string& key_position);

// Mean ||X_H,t - X_D,t|| (ISOEMP's deformation of the demonstration) [m].
double mean_deviation(const Problem& problem, const Snapshot& snapshot);
// Mean and sample standard deviation.
double mean_of(const std::vector<double>& v);
// The sample standard deviation of v (0 for fewer than two values).
double std_of(const std::vector<double>& v);
// Fixed-point text.
std::string fmt(double value, int digits = 3);

}  // namespace isoemp
