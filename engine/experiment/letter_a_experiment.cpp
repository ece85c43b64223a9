// letter-a (paper Fig. 4-5): ISOEMP against STOMP on the planar 3R letter scene from random
// initial placements; mean +- std of the total cost per update.
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "experiment/experiment_list.h"
#include "experiment/gnuplot.h"
#include "optim/stomp_optimizer.h"
#include "scene/problem_builder.h"

namespace isoemp {
namespace {

// One method's clean total cost per update over the placements, its deformation and its
// first and last cost terms.
struct Series {
  std::vector<std::vector<double>> cost;   // [update][placement]
  std::vector<double> deviation;           // [placement], m
  std::vector<CostBreakdown> first, last;  // [placement]
  explicit Series(int K) : cost(K + 1) {}
  void add(const Problem& problem, const std::vector<std::shared_ptr<const Snapshot>>& h) {
    // A converged search ends early: its last cost stands for the rest.
    for (size_t u = 0; u < cost.size(); ++u) {
      cost[u].push_back(h[std::min(u, h.size() - 1)]->cost.total);
    }
    deviation.push_back(mean_deviation(problem, *h.back()));
    first.push_back(h.front()->cost);
    last.push_back(h.back()->cost);
  }
  double mean(int u) const { return mean_of(cost[u]); }
  double stdev(int u) const { return std_of(cost[u]); }
  int K() const { return static_cast<int>(cost.size()) - 1; }
  double first_mean() const { return mean(0); }
  double last_mean() const { return mean(K()); }
  double deviation_cm() const { return 100 * mean_of(deviation); }
  // The mean of one cost term over the placements.
  static double term(const std::vector<CostBreakdown>& c, double CostBreakdown::*field) {
    std::vector<double> v;
    for (const CostBreakdown& b : c) v.push_back(b.*field);
    return mean_of(v);
  }
  // "tracking a, dissimilarity b, collision c" (the means), for the report's reasons.
  static std::string terms(const std::vector<CostBreakdown>& c, const char* ik_name) {
    return std::string(ik_name) + " " + fmt(term(c, &CostBreakdown::ik), 1) + ", dissimilarity " +
           fmt(term(c, &CostBreakdown::dissimilarity), 1) + ", collision " +
           fmt(term(c, &CostBreakdown::collision), 1);
  }
};

// The first update from which the mean of `a` stays below that of `b` to the end; -1 when it
// does not end below.
int below_from(const Series& a, const Series& b) {
  int from = -1;
  for (int u = a.K(); u >= 0 && a.mean(u) < b.mean(u); --u) from = u;
  return from;
}

// A STOMP column: its results.json prefix, its name, its colour in cost.png, its settings.
struct Variant {
  std::string key, name, colour;
  StompSettings settings;
  Series series;
};

const char* held(bool yes) { return yes ? "**held**" : "**not held**"; }

}  // namespace

std::string run_letter_a_experiment(const ExperimentContext& cx) {
  const bool quick = cx.options.quick;
  const int placements = quick ? 3 : 25;
  Scene base = cx.scene("letter_a_planar3r.json");
  if (quick) {
    base.optimizer.updates = 6;
    base.optimizer.rollouts = 8;
  }
  const int K = base.optimizer.updates;
  const double w = base.weights.w, v1 = base.weights.v1;
  // The baseline as the paper computes it: STOMP's per-step update from the same start, its
  // cost the scene's C_MP on the FK path of the saturated joints (the distance to the
  // demonstration placed in W costs v1, as a deformation does). Variants: that distance also
  // weighted w (as ISOEMP pays w for its IK residual), one weight per roll-out (ISOEMP's
  // update), and the floating one: ISOEMP's C with the letter rigidly fitted onto each path.
  StompSettings stomp;
  stomp.sigma = 0.01;  // rad: a tip motion of about ISOEMP's shape noise
  std::vector<Variant> variants = {
      {"stomp", "STOMP (paper's cost)", "#c0392b", stomp, Series(K)},
      {"stomp_w", "STOMP, distance also x w", "#e67e22", stomp, Series(K)},
      {"stomp_episodic", "STOMP, one weight per roll-out", "#7f7f7f", stomp, Series(K)},
      {"stomp_floating", "STOMP, floating", "#27ae60", stomp, Series(K)},
      {"stomp_floating_episodic", "STOMP, floating, one weight per roll-out", "#8e44ad", stomp,
       Series(K)}};
  variants[1].settings.tracking_weight = -1.0;
  variants[2].settings.per_step = false;
  variants[3].settings.tracking_weight = -1.0;
  variants[3].settings.floating = true;
  variants[4].settings = variants[3].settings;
  variants[4].settings.per_step = false;
  const Variant& sto = variants[0];
  const Variant& stv = variants[1];
  const Variant& ste = variants[2];
  const Variant& stf = variants[3];
  const Variant& stfe = variants[4];

  // Placements around the scene's: the letter stays partly out of reach and near the circle.
  std::mt19937_64 rng(cx.options.seed);
  std::uniform_real_distribution<double> shift(-0.05, 0.05), turn(-0.2, 0.2);
  Series iso(K);
  for (int k = 0; k < placements; ++k) {
    Scene s = base;
    s.location.xyz.x() += shift(rng);
    s.location.xyz.y() += shift(rng);
    s.location.rpy.z() += turn(rng);
    s.optimizer.seed = cx.options.seed * 1000 + k;
    const IsoempRun a = run_isoemp(s, cx.options.threads);
    iso.add(*a.problem, a.history);
    const std::shared_ptr<const Problem> problem = build_problem(s);
    for (Variant& v : variants) {
      StompOptimizer b(problem, v.settings, cx.options.threads);
      b.run();
      v.series.add(*problem, b.history());
      if (k == 0 && (&v == &sto || &v == &stf)) {
        // Nearly from above: the letter is planar.
        cx.picture(*problem, *b.history().back(), v.key + "_final", 1.3);
      }
    }
    if (k == 0) cx.picture(*a.problem, *a.result, "isoemp_final", 1.3);
  }

  nlohmann::json r;
  std::ostringstream csv, dat;
  csv << "update,isoemp_mean,isoemp_std";
  for (const Variant& v : variants) csv << "," << v.key << "_mean," << v.key << "_std";
  csv << "\n";
  int crossover = -1;
  for (int u = 0; u <= K; ++u) {
    r["isoemp_mean"].push_back(iso.mean(u));
    r["isoemp_std"].push_back(iso.stdev(u));
    csv << u << "," << iso.mean(u) << "," << iso.stdev(u);
    dat << u << " " << iso.mean(u) << " " << iso.stdev(u);
    for (const Variant& v : variants) {
      r[v.key + "_mean"].push_back(v.series.mean(u));
      r[v.key + "_std"].push_back(v.series.stdev(u));
      csv << "," << v.series.mean(u) << "," << v.series.stdev(u);
      dat << " " << v.series.mean(u) << " " << v.series.stdev(u);
    }
    csv << "\n";
    dat << "\n";
    if (crossover < 0 && iso.mean(u) < sto.series.mean(u)) crossover = u;
  }
  r["isoemp_final_mean"] = iso.last_mean();
  r["isoemp_final_std"] = iso.stdev(K);
  r["isoemp_deviation_cm"] = iso.deviation_cm();
  r["isoemp_final_collision_mean"] = Series::term(iso.last, &CostBreakdown::collision);
  for (const Variant& v : variants) {
    r[v.key + "_final_mean"] = v.series.last_mean();
    r[v.key + "_final_std"] = v.series.stdev(K);
    r[v.key + "_deviation_cm"] = v.series.deviation_cm();
    r[v.key + "_isoemp_below_from"] = below_from(iso, v.series);
  }
  r["stomp_sigma_rad"] = stomp.sigma;
  r["stomp_w_tracking_weight"] = w;
  r["first_update_isoemp_below"] = crossover;
  r["stomp_initial_collision_mean"] = Series::term(sto.series.first, &CostBreakdown::collision);
  r["stomp_final_collision_mean"] = Series::term(sto.series.last, &CostBreakdown::collision);
  r["placements"] = placements;
  r["updates"] = K;
  r["rollouts"] = base.optimizer.rollouts;
  r["seed"] = cx.options.seed;
  r["quick"] = quick;
  cx.write("costs.csv", csv.str());

  // Every method's mean as a line over its mean +- 1 std as a patch (the paper's Fig. 5b).
  std::string plot = "plot ";
  const auto series_plot = [&](int column, const std::string& colour, const std::string& name) {
    const std::string m = "$" + std::to_string(column), s = "$" + std::to_string(column + 1);
    plot += std::string(plot.size() > 5 ? ", " : "") + "'c.dat' u 1:((" + m + "-" + s + ")>0?" + m +
            "-" + s + ":0):(" + m + "+" + s + ") w filledcurves lc rgb '" + colour +
            "' notitle, '' u 1:" + std::to_string(column) + " w l lw 2 lc rgb '" + colour +
            "' t \"" + name + "\"";
  };
  series_plot(2, "#1f4e9c", "ISOEMP");
  for (size_t i = 0; i < variants.size(); ++i) {
    series_plot(4 + 2 * static_cast<int>(i), variants[i].colour, variants[i].name);
  }
  plot_png(cx.path("cost.png"),
           "set title 'letter a: total cost, mean +- 1 std over " + std::to_string(placements) +
               " placements'\nset xlabel 'update'\nset ylabel 'total cost'\nset yrange [0:*]\n"
               "set key top right\nset style fill transparent solid 0.15 noborder\n" +
               plot,
           {{"c.dat", dat.str()}});

  const auto order = [](double a, double b) { return a > b ? "higher" : "lower"; };
  const auto size = [](double a, double b) { return a > b ? "larger" : "smaller"; };
  std::ostringstream md, claims;
  md << "# letter-a: ISOEMP against STOMP (paper Fig. 4-5)\n\n"
     << kPaperSearchNote << "\n\n"
     << "Planar 3R, the letter \"a\" from " << placements << " random initial placements (x, y "
     << "+-5 cm, yaw +-0.2 rad around the scene's), " << K << " updates of "
     << base.optimizer.rollouts << " roll-outs each for every method" << (quick ? " (--quick)" : "")
     << ".\n\n![cost](cost.png)\n\n| | ISOEMP";
  for (const Variant& v : variants) md << " | " << v.name;
  md << " | paper |\n| ---";
  for (size_t i = 0; i <= variants.size() + 1; ++i) md << " | ---";
  md << " |\n| initial mean cost | " << fmt(iso.first_mean(), 1);
  for (const Variant& v : variants) md << " | " << fmt(v.series.first_mean(), 1);
  md << " | ISOEMP higher |\n| final mean cost (std) | " << fmt(iso.last_mean(), 1) << " ("
     << fmt(iso.stdev(K), 1) << ")";
  for (const Variant& v : variants) {
    md << " | " << fmt(v.series.last_mean(), 1) << " (" << fmt(v.series.stdev(K), 1) << ")";
  }
  md << " | ISOEMP lower |\n| ISOEMP below from update | ";
  for (const Variant& v : variants) md << " | " << below_from(iso, v.series);
  md << " | about 10 |\n| mean deformation of the letter [cm] | " << fmt(iso.deviation_cm(), 2);
  for (const Variant& v : variants) md << " | " << fmt(v.series.deviation_cm(), 2);
  md << " | ISOEMP less |\n\n"
     << "\"ISOEMP below from update\" is the first update from which ISOEMP's mean stays below "
        "that variant's to the end (-1: it does not end below).\n\n";

  // The paper's three claims, against each variant, with the cost terms behind them.
  md << "## The paper's three claims, variant by variant\n\n"
     << "ISOEMP's terms, mean over the placements: at the start " << Series::terms(iso.first, "IK")
     << "; at the end " << Series::terms(iso.last, "IK") << ".\n\n";
  for (const Variant& v : variants) {
    const Series& s = v.series;
    const int from = below_from(iso, s);
    const bool starts = iso.first_mean() > s.first_mean();
    const bool ends = iso.last_mean() < s.last_mean();
    const bool deforms = iso.deviation_cm() < s.deviation_cm();
    const char* tracking = s.first.empty() || Series::term(s.first, &CostBreakdown::ik) == 0.0
                               ? "tracking (off)"
                               : "tracking x w";
    md << "### " << v.name << "\n\n"
       << "- ISOEMP starts higher: " << held(starts) << " (" << fmt(iso.first_mean(), 1)
       << " against " << fmt(s.first_mean(), 1)
       << "; this variant's start: " << Series::terms(s.first, tracking) << ").\n"
       << "- ISOEMP ends lower, after about 10 updates: " << held(ends) << " ("
       << fmt(iso.last_mean(), 1) << " against " << fmt(s.last_mean(), 1);
    if (ends) md << ", below from update " << from;
    md << "; this variant's end: " << Series::terms(s.last, tracking) << ").\n"
       << "- ISOEMP deforms the letter less: " << held(deforms) << " ("
       << fmt(iso.deviation_cm(), 2) << " cm against " << fmt(s.deviation_cm(), 2) << " cm).\n\n";
    claims << "  vs " << v.name << ": starts higher " << (starts ? "held" : "NOT held")
           << ", ends lower " << (ends ? "held" : "NOT held");
    if (ends) claims << " (from update " << from << ")";
    claims << ", deforms less " << (deforms ? "held" : "NOT held") << "\n";
  }

  md << "## Why\n\n"
     << "STOMP optimizes q_1:T directly: smooth clipped noise per joint over all T steps (sigma "
     << stomp.sigma << " rad), every sample saturated at the joint limits, started from the "
     << "IK tracking of the initial placement (ISOEMP's first clean roll-out: the same initial "
     << "conditions), with STOMP's own update: every time step weighs the roll-outs by its own "
     << "cost (the REPS weighting, per step). In the paper's cost (the default column) it pays "
     << "the scene's C_MP computed on the FK path of the saturated joints: the dissimilarity "
     << "v1 = " << v1 << " between that path and the demonstration pinned at the initial "
     << "placement, the collision and the via-points.\n\n"
     << "Pinned: STOMP pays v1 = " << v1 << " per metre of the miss (the part of the letter out "
     << "of reach) for which ISOEMP pays w = " << w << " per metre of IK residual, so ISOEMP "
     << "starts " << order(iso.first_mean(), sto.series.first_mean())
     << " (the paper: higher), and STOMP keeps that cheap miss to the end: it clears the "
     << "collision (" << fmt(Series::term(sto.series.first, &CostBreakdown::collision), 1) << " -> "
     << fmt(Series::term(sto.series.last, &CostBreakdown::collision), 1)
     << ") by bending the joint path, which it cannot float away from the pinned letter. "
     << "ISOEMP moves the whole letter (theta_L) and bends it (theta_S), paying v1 per metre "
     << "of deformation against w per metre of residual: it trades deformation for reach at w / "
     << "v1 = " << fmt(w / v1, 0) << ". ISOEMP ends "
     << order(iso.last_mean(), sto.series.last_mean()) << " (the paper: lower), deforming "
     << size(iso.deviation_cm(), sto.series.deviation_cm()) << " than STOMP (the paper: less).\n\n"
     << "Distance also x w (an earlier baseline of ours): STOMP pays w + v1 for the miss ISOEMP "
     << "pays w for, and starts " << order(stv.series.first_mean(), iso.first_mean())
     << " than ISOEMP; still pinned, it keeps close to the placed letter (deformation "
     << fmt(stv.series.deviation_cm(), 2) << " cm) and keeps paying w for the part out of "
     << "reach.\n\n"
     << "One weight per roll-out from its total cost (ISOEMP's update): "
     << fmt(ste.series.first_mean(), 1) << " -> " << fmt(ste.series.last_mean(), 1)
     << ": a weighted mean of smooth noise over the whole motion cannot clear the collision's "
        "few steps without moving all the others. STOMP's projection of the update through M "
        "(StompSettings::smooth_update) is off: built on the clipped covariance, M spans the "
        "whole motion, so it spreads a local update over all of it and shrinks it by its share "
        "of T.\n\n"
     << "Floating (the paper's \"the trajectory is allowed to float in the workspace\"): "
     << "ISOEMP's C on the FK path, the letter placed on each roll-out's path by its best "
     << "rigid fit (Kabsch/Procrustes about z, the scene's locked z, roll and pitch kept), so "
     << "that moving the whole letter costs nothing and STOMP searches the location through "
     << "its joint noise. A STOMP path is always reached, so the part of the fitted letter it "
     << "misses is both what ISOEMP's IK term charges (w) and a deformation (v1): it pays w + "
     << "v1 = " << fmt(w + v1, 0) << " per metre of it, ISOEMP w for a residual or v1 for a "
     << "deformation, whichever its search chooses. With STOMP's per-step update the samples' "
     << "step costs are measured against the current path's fit (against each sample's own, "
     << "the update combined steps measured against different letters and the cost rose "
     << "several times over); with one weight per roll-out each sample has its own fit. It "
     << "goes " << fmt(stf.series.first_mean(), 1) << " -> " << fmt(stf.series.last_mean(), 1)
     << " (one weight per roll-out: " << fmt(stfe.series.first_mean(), 1) << " -> "
     << fmt(stfe.series.last_mean(), 1) << "), keeping the shape ("
     << fmt(stf.series.deviation_cm(), 2) << " cm) and paying "
     << fmt(Series::term(stf.series.last, &CostBreakdown::ik), 1)
     << " at the end for the part of the letter it still does not reach: to bring the letter "
        "into reach it must move every step of the path together, which per-joint noise of "
     << stomp.sigma << " rad rarely does and the per-step update charges step by step against "
     << "the letter where it is; ISOEMP moves the whole letter with one component of theta_L. "
     << "Its deformation is larger for the reason above: at v1 = " << v1 << " against w = " << w
     << " bending the letter into reach is ISOEMP's cheap answer (dissimilarity "
     << fmt(Series::term(iso.last, &CostBreakdown::dissimilarity), 1) << ", IK "
     << fmt(Series::term(iso.last, &CostBreakdown::ik), 1) << " at the end), while the "
     << "floating STOMP pays w + v1 for any deformation.\n\n"
     << "Absolute numbers depend on our letter, arm and noise scales, not the paper's.\n\n"
     << "ISOEMP solution (placement 0): ![isoemp](isoemp_final.png) STOMP solution: "
     << "![stomp](stomp_final.png) floating STOMP: ![stomp floating](stomp_floating_final.png)\n";
  cx.write("report.md", md.str());
  cx.write("results.json", r.dump(2) + "\n");

  std::ostringstream table;
  const auto row = [&](const std::string& name, const Series& s) {
    std::string label = name;
    label.resize(std::max<size_t>(label.size(), 31), ' ');
    table << label << " " << fmt(s.first_mean(), 1) << "  " << fmt(s.last_mean(), 1) << "  "
          << fmt(s.deviation_cm(), 2) << "\n";
  };
  table << "letter-a                        initial  final  deform[cm]\n";
  row("ISOEMP", iso);
  for (const Variant& v : variants) row(v.name, v.series);
  table << "paper: ISOEMP starts higher, below STOMP after ~10 updates, ends lower, deforms "
           "less. Here, ISOEMP\n"
        << claims.str();
  return table.str();
}

}  // namespace isoemp
