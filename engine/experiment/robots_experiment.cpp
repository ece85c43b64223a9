// robots (paper Fig. 9): the same swing, costs and update count on SCARA, IRB 140 and LWR4.
#include <algorithm>
#include <sstream>

#include <nlohmann/json.hpp>

#include "experiment/experiment_list.h"

namespace isoemp {

std::string run_robots_experiment(const ExperimentContext& cx) {
  const std::vector<std::string> robots = {"scara", "irb140", "lwr4"};
  const std::vector<double> paper_ik = {1.00, 0.35, 0.40}, paper_dev = {69, 48, 29};
  IkDeviationSeries series;
  int updates = 0, rollouts = 0;
  for (const std::string& robot : robots) {
    Scene s = cx.scene("golf_" + robot + ".json");
    // Shared: the swing, weights, noise and counts; each robot keeps its scene's placement
    // and q0 (the bases differ in height and reach).
    kinematic_study(s);
    s.weights.v1 = 10;
    s.location.sigma.setConstant(0.02);
    s.optimizer.updates = cx.options.quick ? 8 : 100;
    s.optimizer.rollouts = cx.options.quick ? 8 : 30;
    updates = s.optimizer.updates;
    rollouts = s.optimizer.rollouts;
    const IsoempRun run = run_isoemp(s, cx.options.threads);
    const Snapshot& last = *run.result;
    series.add(run);
    cx.picture(*run.problem, last, robot);
  }
  const PaperComparison paper = compare_with_paper(cx, series, robots, robots, paper_ik, paper_dev,
                                                   "robots.csv", "robot", "top right");
  const std::vector<double> ikn = series.ik_normalized();
  const std::vector<double>& dev = series.deviation_cm;

  nlohmann::json r;
  r["robots"] = robots;
  for (const auto& [key, values] : paper.results) r[key] = values;
  r["updates"] = updates;
  r["rollouts"] = rollouts;
  r["seed"] = cx.options.seed;
  r["quick"] = cx.options.quick;
  std::ostringstream md, table;
  md << "# robots: one swing, three arms (paper Fig. 9)\n\n"
     << kPaperSearchNote << "\n\n"
     << kKinematicStudyNote << "\n\n"
     << "The golf swing at scale (1.2, 1.2, 0.4) as in golf-scale, w = 100, v1 = 10, no "
        "obstacles or via-point, "
     << updates << " updates of " << rollouts << " roll-outs"
     << (cx.options.quick ? " (--quick)" : "")
     << "; each arm starts from its shipped scene's placement and q0.\n\n"
     << "| robot | IK normalized | paper | deviation [cm] | paper | mean IK error [m] |\n"
     << "| --- | --- | --- | --- | --- | --- |\n"
     << paper.markdown_rows;
  table << "robots     IK norm (paper)   deviation cm (paper)\n";
  for (size_t i = 0; i < robots.size(); ++i) {
    table << robots[i] << std::string(11 - robots[i].size(), ' ') << fmt(ikn[i], 2) << " ("
          << fmt(paper_ik[i], 2) << ")       " << fmt(dev[i], 1) << " (" << fmt(paper_dev[i], 0)
          << ")\n";
  }
  md << "\n![IK](ik_normalized.png) ![deviation](deviation.png)\n\n"
     << "The paper finds the SCARA worst on both counts and the LWR4 deforming the swing least. "
        "Our arms are this project's URDFs and our swing is not the paper's, so only the order "
        "is comparable.\n\n"
     << "Solutions: ![scara](scara.png) ![irb140](irb140.png) ![lwr4](lwr4.png)\n";
  cx.write("report.md", md.str());
  cx.write("results.json", r.dump(2) + "\n");
  return table.str();
}

}  // namespace isoemp
