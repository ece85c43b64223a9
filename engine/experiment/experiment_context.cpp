#include "experiment/experiment_context.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "experiment/gnuplot.h"
#include "optim/isoemp_optimizer.h"
#include "render/headless_picture.h"
#include "report/atomic_file.h"
#include "scene/problem_builder.h"

namespace isoemp {

const char* const kPaperSearchNote =
    "Search: the paper's Algorithm 2 verbatim (REPS, fixed exploration covariance: "
    "optimizer.decay 1, covariance \"fixed\", deliver \"last\", no convergence test, "
    "via-points in the cost alone: via_points \"cost\"), so that "
    "the trends compare with the paper's figures; `isoemp run` defaults differ "
    "(docs/search.md).";

void paper_search(OptimizerSettings& o) {
  o.method = UpdaterMethod::kReps;
  o.decay = 1.0;
  o.covariance = CovarianceUpdate::kFixed;
  o.deliver = Delivery::kLast;
  o.tolerance = 0.0;
  o.via_points = ViaPointHandling::kCost;
}

const char* const kKinematicStudyNote =
    "A kinematic study, as the paper's: the limits term is off (`\"limits\": {\"enabled\": "
    "false}`). At the scenes' time scales this swing, 1.2 times as wide, is too fast for every "
    "arm, and v4 would outweigh reach and shape alike; `isoemp experiment speeds` judges the "
    "limits.";

void kinematic_study(Scene& s) {
  s.demonstration.scale = Eigen::Vector3d(1.2, 1.2, 0.4);
  s.obstacles.clear();
  s.via_points.clear();
  s.weights.w = 100;
  s.shape.sigma = 0.05;  // the shape must move by decimetres
  s.limits.enabled = false;
}

Scene ExperimentContext::scene(const std::string& file) const {
  Scene s = load_scene(options.assets + "/scenes/" + file);
  // The experiments keep the timing they were measured with: the demonstrated clock, slowed
  // uniformly as the golf scenes were before their timing became "follow", and the v4 term.
  s.timing.mode = TimingMode::kFixed;
  for (const auto& [scene, scale] : {std::pair{"golf_lwr4.json", 8.0},
                                     {"golf_lwr4_arm.json", 8.0},
                                     {"golf_irb140.json", 2.5},
                                     {"golf_scara.json", 10.0}}) {
    if (file == scene) s.demonstration.time_scale = scale;
  }
  s.optimizer.seed = options.seed;
  paper_search(s.optimizer);
  return s;
}

void ExperimentContext::write(const std::string& name, const std::string& content) const {
  write_file_atomically(path(name), content);
}

void ExperimentContext::picture(const Problem& problem, const Snapshot& snapshot,
                                const std::string& name, double elevation) const {
  if (!options.pictures) return;
  PictureOptions p;
  p.width = options.quick ? 480 : 960;
  p.height = options.quick ? 360 : 720;
  p.frame.ghosts = 4;
  FrameOptions all = p.frame;
  all.ghosts = 8;  // frame the robot over the whole motion
  p.camera = OrbitCamera::fitting(make_render_frame(problem, snapshot, all).extent_points(),
                                  static_cast<double>(p.width) / p.height, 0.6, elevation);
  write_picture(problem, snapshot, p, path(name + ".png"));
}

IsoempRun run_isoemp(const Scene& scene, int threads) {
  return run_isoemp(build_problem(scene), threads);
}

IsoempRun run_isoemp(std::shared_ptr<Problem> problem, int threads) {
  IsoempRun run;
  run.problem = std::move(problem);
  IsoempOptimizer optimizer(run.problem, threads);
  optimizer.run();
  run.history = optimizer.history();
  run.result = optimizer.result();
  return run;
}

double mean_deviation(const Problem& problem, const Snapshot& snapshot) {
  return (problem.X_H - snapshot.X_D).rowwise().norm().mean();
}

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
}

double std_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean_of(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}

std::string fmt(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

void IkDeviationSeries::add(const IsoempRun& run) {
  const Snapshot& last = *run.result;
  ik.push_back(last.cost.ik);
  deviation_cm.push_back(100 * mean_deviation(*run.problem, last));
  mean_ik_error_m.push_back(last.e.mean());
}

std::vector<double> IkDeviationSeries::ik_normalized() const {
  const double top = ik.empty() ? 0.0 : *std::max_element(ik.begin(), ik.end());
  std::vector<double> out;
  for (double c : ik) out.push_back(top > 0 ? c / top : 0.0);
  return out;
}

PaperComparison compare_with_paper(const ExperimentContext& cx, const IkDeviationSeries& series,
                                   const std::vector<std::string>& labels,
                                   const std::vector<std::string>& bar_labels,
                                   const std::vector<double>& paper_ik,
                                   const std::vector<double>& paper_dev,
                                   const std::string& csv_name, const std::string& label_column,
                                   const std::string& key_position) {
  const std::vector<double>& ik = series.ik;
  const std::vector<double>& dev = series.deviation_cm;
  const std::vector<double>& err = series.mean_ik_error_m;
  const std::vector<double> ikn = series.ik_normalized();
  std::ostringstream csv, bars, md;
  csv << label_column
      << ",ik_cost,ik_normalized,deviation_cm,mean_ik_error_m,paper_ik_normalized,"
         "paper_deviation_cm\n";
  for (size_t i = 0; i < labels.size(); ++i) {
    csv << labels[i] << "," << ik[i] << "," << ikn[i] << "," << dev[i] << "," << err[i] << ","
        << paper_ik[i] << "," << paper_dev[i] << "\n";
    bars << bar_labels[i] << " " << ikn[i] << " " << paper_ik[i] << " " << dev[i] << " "
         << paper_dev[i] << "\n";
    md << "| " << labels[i] << " | " << fmt(ikn[i], 2) << " | " << fmt(paper_ik[i], 2) << " | "
       << fmt(dev[i], 1) << " | " << fmt(paper_dev[i], 0) << " | " << fmt(err[i], 4) << " |\n";
  }
  cx.write(csv_name, csv.str());
  plot_paper_bars(cx.options.out, bars.str(), key_position);
  return {md.str(),
          {{"ik_normalized", ikn},
           {"deviation_cm", dev},
           {"ik_cost", ik},
           {"mean_ik_error_m", err},
           {"paper_ik_normalized", paper_ik},
           {"paper_deviation_cm", paper_dev}}};
}

}  // namespace isoemp
