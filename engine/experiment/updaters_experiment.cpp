// updaters: which search converges? REPS and PI^2 with and without covariance decay, REPS with
// an adapted covariance, and CMA-ES, each on the letter and two golf scenes over several seeds;
// the delivered (best so far) cost per update, its spread, and the time to get near the end.
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "experiment/experiment_list.h"
#include "experiment/gnuplot.h"

namespace isoemp {
namespace {

constexpr double kDecay = 0.95;  // "-decay": every sigma x 0.95 per update

struct Method {
  std::string name;
  void (*configure)(OptimizerSettings&);
};

const std::vector<Method>& methods() {
  static const std::vector<Method> list = {
      {"reps", [](OptimizerSettings& o) { o.method = UpdaterMethod::kReps, o.decay = 1.0; }},
      {"reps-decay",
       [](OptimizerSettings& o) { o.method = UpdaterMethod::kReps, o.decay = kDecay; }},
      {"reps-adapted",
       [](OptimizerSettings& o) {
         o.method = UpdaterMethod::kReps;
         o.covariance = CovarianceUpdate::kAdapted;
       }},
      {"pi2", [](OptimizerSettings& o) { o.method = UpdaterMethod::kPi2, o.decay = 1.0; }},
      {"pi2-decay", [](OptimizerSettings& o) { o.method = UpdaterMethod::kPi2, o.decay = kDecay; }},
      {"cma-es", [](OptimizerSettings& o) { o.method = UpdaterMethod::kCmaes; }},
  };
  return list;
}

// The delivered cost after each update: the best clean cost seen so far.
std::vector<double> delivered_per_update(const IsoempRun& run) {
  std::vector<double> out;
  for (const auto& s : run.history) {
    out.push_back(out.empty() ? s->cost.total : std::min(out.back(), s->cost.total));
  }
  return out;
}

}  // namespace

std::string run_updaters_experiment(const ExperimentContext& cx) {
  const std::vector<std::string> scenes = {"letter_a_planar3r", "golf_lwr4", "golf_irb140"};
  const int seeds = cx.options.seeds > 0 ? cx.options.seeds : cx.options.quick ? 2 : 10;
  nlohmann::json r;
  r["methods"] = nlohmann::json::array();
  for (const Method& m : methods()) r["methods"].push_back(m.name);
  r["scenes"] = scenes;
  r["seeds"] = seeds;
  r["quick"] = cx.options.quick;
  std::ostringstream md, table, plot;
  md << "# updaters: which search converges\n\n"
     << "Each method runs each scene with seeds " << cx.options.seed << " to "
     << cx.options.seed + seeds - 1 << " (the scene's updates and roll-outs"
     << (cx.options.quick ? ", reduced by --quick" : "")
     << "), delivering its best clean roll-out. \"-decay\" multiplies every exploration "
        "std-dev by optimizer.decay = "
     << kDecay
     << " per update down to min_sigma_fraction = " << OptimizerSettings{}.min_sigma_fraction
     << "; \"reps-adapted\" also adapts the covariance by weighted maximum likelihood; "
        "CMA-ES controls its own step size. The delivered cost never rises, so the curves "
        "fall monotonically; the question is how low and how fast. `reps` is the paper's "
        "Algorithm 2 (with delivery of the best).\n\n"
     << "| scene | method | final mean | final std | updates to 1.1x final | seconds per run |\n"
     << "| --- | --- | ---: | ---: | ---: | ---: |\n";
  table << "scene method final_mean final_std updates_to_1.1x seconds\n";
  std::map<std::string, std::string> data;
  for (const std::string& name : scenes) {
    Scene base = cx.scene(name + ".json");
    // The defaults of `isoemp run` but for the method under test, and the whole budget.
    const OptimizerSettings defaults;
    base.optimizer.deliver = defaults.deliver;
    base.optimizer.decay = defaults.decay;
    base.optimizer.min_sigma_fraction = defaults.min_sigma_fraction;
    base.optimizer.covariance = defaults.covariance;
    base.optimizer.tolerance = 0.0;
    if (cx.options.quick) {
      base.optimizer.updates = 6;
      base.optimizer.rollouts = 6;
    }
    std::ostringstream curves;  // per update: mean and std of each method
    std::vector<std::vector<double>> means, stds;
    for (const Method& m : methods()) {
      std::vector<std::vector<double>> runs;
      double seconds = 0.0;
      for (int k = 0; k < seeds; ++k) {
        Scene s = base;
        m.configure(s.optimizer);
        s.optimizer.seed = cx.options.seed + k;
        const auto start = std::chrono::steady_clock::now();
        runs.push_back(delivered_per_update(run_isoemp(s, cx.options.threads)));
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      }
      const size_t U = runs.front().size();
      std::vector<double> mean(U), sd(U);
      for (size_t u = 0; u < U; ++u) {
        std::vector<double> at;
        for (const auto& run : runs) at.push_back(run[std::min(u, run.size() - 1)]);
        mean[u] = mean_of(at);
        sd[u] = std_of(at);
      }
      int to_1p1 = static_cast<int>(U) - 1;
      for (size_t u = 0; u < U; ++u) {
        if (mean[u] <= 1.1 * mean.back()) {
          to_1p1 = static_cast<int>(u);
          break;
        }
      }
      r["final_mean"][name][m.name] = mean.back();
      r["final_std"][name][m.name] = sd.back();
      r["updates_to_1p1"][name][m.name] = to_1p1;
      r["seconds"][name][m.name] = seconds / seeds;
      md << "| " << name << " | " << m.name << " | " << fmt(mean.back(), 3) << " | "
         << fmt(sd.back(), 3) << " | " << to_1p1 << " | " << fmt(seconds / seeds, 2) << " |\n";
      table << name << " " << m.name << " " << fmt(mean.back(), 3) << " " << fmt(sd.back(), 3)
            << " " << to_1p1 << " " << fmt(seconds / seeds, 2) << "\n";
      means.push_back(mean);
      stds.push_back(sd);
    }
    for (size_t u = 0; u < means.front().size(); ++u) {
      curves << u;
      for (size_t i = 0; i < means.size(); ++i) {
        // The band's lower edge stays positive on the log axis.
        curves << " " << means[i][u] << " "
               << std::max(means[i][u] - stds[i][u], 1e-3 * means[i][u]) << " "
               << means[i][u] + stds[i][u];
      }
      curves << "\n";
    }
    const std::string file = name + ".dat";
    data[file] = curves.str();
    plot << "set title '" << name << "' noenhanced\nplot ";
    for (size_t i = 0; i < methods().size(); ++i) {
      const int c = 2 + 3 * static_cast<int>(i);
      plot << (i ? ", " : "") << "'" << file << "' using 1:" << c + 1 << ":" << c + 2
           << " with filledcurves fs transparent solid 0.15 lc " << i + 1 << " notitle, '" << file
           << "' using 1:" << c << " with lines lw 2 lc " << i + 1 << " title '"
           << methods()[i].name << "'";
    }
    plot << "\n";
  }
  plot_png(cx.path("updaters.png"),
           "set multiplot layout 1,3\nset logscale y\nset xlabel 'update'\n"
           "set ylabel 'delivered cost (mean +- std)'\nset key top right\nset grid\n" +
               plot.str() + "unset multiplot\n",
           data, 1500, 500);
  md << "\n![delivered cost per update](updaters.png)\n";
  cx.write("report.md", md.str());
  cx.write("results.json", r.dump(2) + "\n");
  return table.str();
}

}  // namespace isoemp
