// golf-scale (paper Fig. 8): the golf swing scaled 3x in X and Y on the IRB 140, w = 100,
// v1 in {1, 10, 100}, no obstacles: the trade between reaching and keeping the shape.
#include <algorithm>
#include <sstream>

#include <nlohmann/json.hpp>

#include "experiment/experiment_list.h"

namespace isoemp {

std::string run_golf_scale_experiment(const ExperimentContext& cx) {
  Scene base = cx.scene("golf_irb140.json");
  // The raw swing is 2 m across; at 0.4 it fits the IRB 140 like the paper's, then 3x in X, Y.
  kinematic_study(base);
  if (cx.options.quick) {
    base.optimizer.updates = 8;
    base.optimizer.rollouts = 8;
  }
  const std::vector<double> v1s = {1, 10, 100};
  const std::vector<double> paper_ik = {0.24, 0.49, 1.00}, paper_dev = {103, 47, 8};
  IkDeviationSeries series;
  for (double v1 : v1s) {
    Scene s = base;
    s.weights.v1 = v1;
    const IsoempRun run = run_isoemp(s, cx.options.threads);
    const Snapshot& last = *run.result;
    series.add(run);
    cx.picture(*run.problem, last, "v1_" + fmt(v1, 0));
  }
  std::vector<std::string> labels, bar_labels;
  for (double v1 : v1s) {
    labels.push_back(fmt(v1, 0));
    bar_labels.push_back("\"v1=" + fmt(v1, 0) + "\"");
  }
  const PaperComparison paper = compare_with_paper(cx, series, labels, bar_labels, paper_ik,
                                                   paper_dev, "golf_scale.csv", "v1", "top left");
  const std::vector<double> ikn = series.ik_normalized();
  const std::vector<double>& dev = series.deviation_cm;

  nlohmann::json r;
  r["v1"] = v1s;
  for (const auto& [key, values] : paper.results) r[key] = values;
  r["updates"] = base.optimizer.updates;
  r["rollouts"] = base.optimizer.rollouts;
  r["seed"] = cx.options.seed;
  r["quick"] = cx.options.quick;

  std::ostringstream md, table;
  md << "# golf-scale: weighing reach against shape (paper Fig. 8)\n\n"
     << kPaperSearchNote << "\n\n"
     << kKinematicStudyNote << "\n\n"
     << "IRB 140, the golf swing at scale (1.2, 1.2, 0.4) (our raw swing is 2 m across; 0.4 "
        "makes it the size the arm can follow, then 3x in X and Y), w = 100, no obstacles and "
        "no via-point, shape noise 0.05 m, "
     << base.optimizer.updates << " updates of " << base.optimizer.rollouts << " roll-outs"
     << (cx.options.quick ? " (--quick)" : "") << ".\n\n"
     << "| v1 | IK normalized | paper | deviation [cm] | paper | mean IK error [m] |\n"
     << "| --- | --- | --- | --- | --- | --- |\n"
     << paper.markdown_rows;
  table << "golf-scale   v1   IK norm (paper)   deviation cm (paper)\n";
  for (size_t i = 0; i < v1s.size(); ++i) {
    table << "           " << fmt(v1s[i], 0) << "   " << fmt(ikn[i], 2) << " ("
          << fmt(paper_ik[i], 2) << ")        " << fmt(dev[i], 1) << " (" << fmt(paper_dev[i], 0)
          << ")\n";
  }
  md << "\n![IK](ik_normalized.png) ![deviation](deviation.png)\n\n"
     << "The trend to compare: a small v1 lets the shape shrink into reach (low IK cost, large "
        "deviation), a large v1 keeps it (high IK cost, small deviation). Absolute numbers depend "
        "on our swing and the update count.\n\n"
     << "Solutions: ![v1=1](v1_1.png) ![v1=10](v1_10.png) ![v1=100](v1_100.png)\n";
  cx.write("report.md", md.str());
  cx.write("results.json", r.dump(2) + "\n");
  return table.str();
}

}  // namespace isoemp
