#include "experiment/experiment_context.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "optim/isoemp_optimizer.h"
#include "render/headless_picture.h"
#include "report/atomic_file.h"
#include "scene/problem_builder.h"

namespace isoemp {

Scene ExperimentContext::scene(const std::string& file) const {
  Scene s = load_scene(options.assets + "/scenes/" + file);
  s.optimizer.seed = options.seed;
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
  p.camera = OrbitCamera::framing(make_render_frame(problem, snapshot, all).bounds(),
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
  const Snapshot& last = *run.history.back();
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

}  // namespace isoemp
