#include "experiment/scaling_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "experiment/gnuplot.h"
#include "optim/isoemp_optimizer.h"
#include "optim/rollout.h"
#include "report/atomic_file.h"
#include "scene/problem_builder.h"
#include "scene/scene.h"

namespace isoemp {
namespace {

ScalingPoint time_scene(const Scene& scene, const std::string& sweep, const std::string& robot,
                        const ScalingOptions& o) {
  const std::shared_ptr<Problem> problem = build_problem(scene);
  std::vector<double> seconds;
  for (int r = 0; r < o.repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    IsoempOptimizer optimizer(problem, o.threads);
    optimizer.run();
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  ScalingPoint p;
  p.sweep = sweep;
  p.robot = robot;
  p.T = static_cast<int>(problem->X_H.rows());
  p.N = problem->basis.N();
  p.rollouts = problem->optimizer.rollouts;
  p.dof = problem->model->dof();
  p.seconds = seconds[seconds.size() / 2];
  // Every update runs the clean roll-out and the noisy ones; the last update only the clean.
  const double rollouts = (p.rollouts + 1.0) * problem->optimizer.updates + 1.0;
  p.us_per_step = 1e6 * p.seconds / (rollouts * p.T);
  // IK effort per step, read off the initial guess's roll-out.
  RolloutWorkspace workspace(*problem);
  Rollout clean;
  run_rollout(*problem, problem->theta0, 1, workspace, clean);
  p.iterations_per_step = static_cast<double>(clean.ik.iterations) / p.T;
  return p;
}

std::vector<double> column(const std::vector<ScalingPoint>& points, const std::string& sweep,
                           double (*value)(const ScalingPoint&)) {
  std::vector<double> v;
  for (const ScalingPoint& p : points) {
    if (p.sweep == sweep) v.push_back(value(p));
  }
  return v;
}

}  // namespace

double fitted_exponent(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = std::min(x.size(), y.size());
  if (n < 2) return 0.0;
  double mx = 0.0, my = 0.0;
  for (size_t i = 0; i < n; ++i) {
    mx += std::log(x[i]) / n;
    my += std::log(y[i]) / n;
  }
  double sxy = 0.0, sxx = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double dx = std::log(x[i]) - mx;
    sxy += dx * (std::log(y[i]) - my);
    sxx += dx * dx;
  }
  return sxx > 0.0 ? sxy / sxx : 0.0;
}

ScalingStudy run_scaling_study(const ScalingOptions& options) {
  ScalingOptions o = options;
  if (o.quick) o.repeats = 1;
  const std::string scenes = o.assets + "/scenes/";
  auto base = [&](const std::string& file) {
    Scene s = load_scene(scenes + file);
    s.optimizer.updates = o.updates;
    return s;
  };
  const std::vector<int> Ts =
      o.quick ? std::vector<int>{90, 360} : std::vector<int>{90, 180, 360, 720, 1440};
  const std::vector<int> Ns = o.quick ? std::vector<int>{10, 40} : std::vector<int>{10, 20, 40, 80};
  const std::vector<int> Ks =
      o.quick ? std::vector<int>{10, 40} : std::vector<int>{10, 20, 40, 80, 120};
  ScalingStudy study;
  for (int T : Ts) {
    Scene s = base("golf_lwr4.json");
    s.demonstration.options.resample = {};
    s.demonstration.options.resample.samples = T;
    study.points.push_back(time_scene(s, "T", "lwr4", o));
  }
  for (int N : Ns) {
    Scene s = base("golf_lwr4.json");
    s.shape.basis = N;
    study.points.push_back(time_scene(s, "N", "lwr4", o));
  }
  for (int K : Ks) {
    Scene s = base("golf_lwr4.json");
    s.optimizer.rollouts = K;
    study.points.push_back(time_scene(s, "rollouts", "lwr4", o));
  }
  const std::vector<std::pair<std::string, std::string>> robots{
      {"planar3r", "letter_a_planar3r.json"},
      {"scara", "golf_scara.json"},
      {"irb140", "golf_irb140.json"},
      {"lwr4", "golf_lwr4.json"}};
  for (const auto& [robot, file] : robots) {
    if (o.quick && robot != "planar3r" && robot != "lwr4") continue;
    study.points.push_back(time_scene(base(file), "robot", robot, o));
  }

  auto seconds = [](const ScalingPoint& p) { return p.seconds; };
  study.k_T = fitted_exponent(
      column(study.points, "T", [](const ScalingPoint& p) { return static_cast<double>(p.T); }),
      column(study.points, "T", seconds));
  study.k_N = fitted_exponent(
      column(study.points, "N", [](const ScalingPoint& p) { return static_cast<double>(p.N); }),
      column(study.points, "N", seconds));
  study.k_rollouts =
      fitted_exponent(column(study.points, "rollouts",
                             [](const ScalingPoint& p) { return static_cast<double>(p.rollouts); }),
                      column(study.points, "rollouts", seconds));

  std::ostringstream table, csv;
  char line[200];
  std::snprintf(line, sizeof line,
                "isoemp bench scaling: golf_lwr4 (%d updates), %d thread(s), median of %d\n",
                o.updates, o.threads, o.repeats);
  table << line;
  std::snprintf(line, sizeof line, "%-9s %-9s %5s %4s %9s %4s %9s %9s %10s\n", "sweep", "robot",
                "T", "N", "roll-outs", "dof", "seconds", "us/step", "iter/step");
  table << line;
  csv << "sweep,robot,T,N,rollouts,dof,seconds,us_per_step,iterations_per_step\n";
  for (const ScalingPoint& p : study.points) {
    std::snprintf(line, sizeof line, "%-9s %-9s %5d %4d %9d %4d %9.4f %9.3f %10.3f\n",
                  p.sweep.c_str(), p.robot.c_str(), p.T, p.N, p.rollouts, p.dof, p.seconds,
                  p.us_per_step, p.iterations_per_step);
    table << line;
    std::snprintf(line, sizeof line, "%s,%s,%d,%d,%d,%d,%.6f,%.4f,%.4f\n", p.sweep.c_str(),
                  p.robot.c_str(), p.T, p.N, p.rollouts, p.dof, p.seconds, p.us_per_step,
                  p.iterations_per_step);
    csv << line;
  }
  std::snprintf(line, sizeof line, "exponents (time ~ x^k) T=%.2f N=%.2f rollouts=%.2f\n",
                study.k_T, study.k_N, study.k_rollouts);
  table << line;
  study.table = table.str();

  if (!o.out.empty()) {
    write_file_atomically(o.out + "/scaling.csv", csv.str());
    // Each sweep against its own smallest point, on log axes: slope 1 is linear growth.
    std::ostringstream dat;
    for (const std::string sweep : {"T", "N", "rollouts"}) {
      dat << "# " << sweep << "\n";
      const ScalingPoint* first = nullptr;
      for (const ScalingPoint& p : study.points) {
        if (p.sweep != sweep) continue;
        const double x = sweep == "T" ? p.T : sweep == "N" ? p.N : p.rollouts;
        if (!first) first = &p;
        const double x0 = sweep == "T" ? first->T : sweep == "N" ? first->N : first->rollouts;
        dat << x / x0 << " " << p.seconds / first->seconds << "\n";
      }
      dat << "\n\n";
    }
    char title[200];
    std::snprintf(title, sizeof title, "T^{%.2f}, N^{%.2f}, roll-outs^{%.2f}", study.k_T, study.k_N,
                  study.k_rollouts);
    plot_png(o.out + "/scaling.png",
             std::string("set title 'golf\\_lwr4 search time, each sweep against its smallest "
                         "point: ") +
                 title +
                 "'\nset logscale xy\nset xlabel 'x / x_{min}'\nset ylabel 'time / "
                 "time_{min}'\nset key top left\nset grid\n"
                 "plot [1:20] x w l dt 2 lc rgb '#999999' t 'linear', "
                 "'s.dat' i 0 u 1:2 w lp lw 2 pt 7 lc rgb '#1f4e9c' t 'T (samples)', "
                 "'' i 1 u 1:2 w lp lw 2 pt 5 lc rgb '#c0392b' t 'N (basis)', "
                 "'' i 2 u 1:2 w lp lw 2 pt 9 lc rgb '#27ae60' t 'roll-outs'",
             {{"s.dat", dat.str()}});
  }
  return study;
}

}  // namespace isoemp
