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

// One method's clean total cost per update over the placements, and its deformation.
struct Series {
  std::vector<std::vector<double>> cost;                // [update][placement]
  std::vector<double> deviation;                        // [placement], m
  std::vector<double> collision_first, collision_last;  // [placement]
  explicit Series(int K) : cost(K + 1) {}
  void add(const Problem& problem, const std::vector<std::shared_ptr<const Snapshot>>& h) {
    // A converged search ends early: its last cost stands for the rest.
    for (size_t u = 0; u < cost.size(); ++u) {
      cost[u].push_back(h[std::min(u, h.size() - 1)]->cost.total);
    }
    deviation.push_back(mean_deviation(problem, *h.back()));
    collision_first.push_back(h.front()->cost.collision);
    collision_last.push_back(h.back()->cost.collision);
  }
  double mean(int u) const { return mean_of(cost[u]); }
  double stdev(int u) const { return std_of(cost[u]); }
  double first() const { return mean(0); }
  double last() const { return mean(static_cast<int>(cost.size()) - 1); }
  double deviation_cm() const { return 100 * mean_of(deviation); }
};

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
  // The baseline as the paper computes it: STOMP's per-step update from the same start, its
  // cost the scene's C_MP on the FK path of the saturated joints (the distance to the
  // demonstration placed in W costs v1, as a deformation does). Variants: that distance also
  // weighted w (as ISOEMP pays w for its IK residual), and one weight per roll-out (ISOEMP's
  // update).
  StompSettings stomp;
  stomp.sigma = 0.01;  // rad: a tip motion of about ISOEMP's shape noise
  StompSettings stomp_w = stomp;
  stomp_w.tracking_weight = -1.0;
  StompSettings stomp_episodic = stomp;
  stomp_episodic.per_step = false;

  // Placements around the scene's: the letter stays partly out of reach and near the circle.
  std::mt19937_64 rng(cx.options.seed);
  std::uniform_real_distribution<double> shift(-0.05, 0.05), turn(-0.2, 0.2);
  Series iso(K), sto(K), stv(K), ste(K);
  for (int k = 0; k < placements; ++k) {
    Scene s = base;
    s.location.xyz.x() += shift(rng);
    s.location.xyz.y() += shift(rng);
    s.location.rpy.z() += turn(rng);
    s.optimizer.seed = cx.options.seed * 1000 + k;
    const IsoempRun a = run_isoemp(s, cx.options.threads);
    iso.add(*a.problem, a.history);
    const std::shared_ptr<const Problem> problem = build_problem(s);
    StompOptimizer b(problem, stomp, cx.options.threads);
    b.run();
    sto.add(*problem, b.history());
    StompOptimizer c(problem, stomp_w, cx.options.threads);
    c.run();
    stv.add(*problem, c.history());
    StompOptimizer d(problem, stomp_episodic, cx.options.threads);
    d.run();
    ste.add(*problem, d.history());
    if (k == 0) {
      // Nearly from above: the letter is planar.
      cx.picture(*a.problem, *a.result, "isoemp_final", 1.3);
      cx.picture(*problem, *b.history().back(), "stomp_final", 1.3);
    }
  }

  nlohmann::json r;
  std::ostringstream csv, dat;
  csv << "update,isoemp_mean,isoemp_std,stomp_mean,stomp_std,stomp_w_mean,stomp_w_std,"
         "stomp_episodic_mean,stomp_episodic_std\n";
  int crossover = -1;
  for (int u = 0; u <= K; ++u) {
    r["isoemp_mean"].push_back(iso.mean(u));
    r["isoemp_std"].push_back(iso.stdev(u));
    r["stomp_mean"].push_back(sto.mean(u));
    r["stomp_std"].push_back(sto.stdev(u));
    r["stomp_w_mean"].push_back(stv.mean(u));
    r["stomp_w_std"].push_back(stv.stdev(u));
    r["stomp_episodic_mean"].push_back(ste.mean(u));
    r["stomp_episodic_std"].push_back(ste.stdev(u));
    if (crossover < 0 && iso.mean(u) < sto.mean(u)) crossover = u;
    csv << u << "," << iso.mean(u) << "," << iso.stdev(u) << "," << sto.mean(u) << ","
        << sto.stdev(u) << "," << stv.mean(u) << "," << stv.stdev(u) << "," << ste.mean(u) << ","
        << ste.stdev(u) << "\n";
    dat << u << " " << iso.mean(u) << " " << iso.stdev(u) << " " << sto.mean(u) << " "
        << sto.stdev(u) << " " << stv.mean(u) << " " << ste.mean(u) << "\n";
  }
  r["isoemp_final_mean"] = iso.last();
  r["stomp_final_mean"] = sto.last();
  r["isoemp_final_std"] = iso.stdev(K);
  r["stomp_final_std"] = sto.stdev(K);
  r["stomp_w_final_mean"] = stv.last();
  r["stomp_episodic_final_mean"] = ste.last();
  r["stomp_sigma_rad"] = stomp.sigma;
  r["stomp_w_tracking_weight"] = base.weights.w;
  r["first_update_isoemp_below"] = crossover;
  r["isoemp_deviation_cm"] = iso.deviation_cm();
  r["stomp_deviation_cm"] = sto.deviation_cm();
  r["stomp_w_deviation_cm"] = stv.deviation_cm();
  r["stomp_episodic_deviation_cm"] = ste.deviation_cm();
  r["isoemp_final_collision_mean"] = mean_of(iso.collision_last);
  r["stomp_initial_collision_mean"] = mean_of(sto.collision_first);
  r["stomp_final_collision_mean"] = mean_of(sto.collision_last);
  r["placements"] = placements;
  r["updates"] = K;
  r["rollouts"] = base.optimizer.rollouts;
  r["seed"] = cx.options.seed;
  r["quick"] = quick;
  cx.write("costs.csv", csv.str());
  plot_png(cx.path("cost.png"),
           "set title 'letter a: total cost, mean +- 1 std over " + std::to_string(placements) +
               " placements'\nset xlabel 'update'\nset ylabel 'total cost'\nset yrange [0:*]\n"
               "set style fill transparent solid 0.25 noborder\n"
               "plot 'c.dat' u 1:(($2-$3)>0?$2-$3:0):($2+$3) w filledcurves lc rgb "
               "'#1f4e9c' notitle, '' u 1:2 w l lw 2 lc rgb '#1f4e9c' t 'ISOEMP', "
               "'' u 1:(($4-$5)>0?$4-$5:0):($4+$5) w filledcurves lc rgb '#c0392b' notitle, "
               "'' u 1:4 w l lw 2 lc rgb '#c0392b' t 'STOMP', "
               "'' u 1:6 w l lw 2 dt 2 lc rgb '#c0392b' t 'STOMP, distance also x w, mean', "
               "'' u 1:7 w l lw 1 dt 3 lc rgb '#7f7f7f' t 'STOMP, one weight per roll-out, mean'",
           {{"c.dat", dat.str()}});

  const auto order = [](double a, double b) { return a > b ? "higher" : "lower"; };
  const auto size = [](double a, double b) { return a > b ? "larger" : "smaller"; };
  std::ostringstream md;
  md << "# letter-a: ISOEMP against STOMP (paper Fig. 4-5)\n\n"
     << kPaperSearchNote << "\n\n"
     << "Planar 3R, the letter \"a\" from " << placements << " random initial placements (x, y "
     << "+-5 cm, yaw +-0.2 rad around the scene's), " << K << " updates of "
     << base.optimizer.rollouts << " roll-outs each for every method" << (quick ? " (--quick)" : "")
     << ".\n\n![cost](cost.png)\n\n"
     << "| | ISOEMP | STOMP (paper's cost) | STOMP, distance also x w | STOMP, one weight per "
        "roll-out | paper |\n| --- | --- | --- | --- | --- | --- |\n"
     << "| initial mean cost | " << fmt(iso.first(), 1) << " | " << fmt(sto.first(), 1) << " | "
     << fmt(stv.first(), 1) << " | " << fmt(ste.first(), 1) << " | ISOEMP higher |\n"
     << "| final mean cost | " << fmt(iso.last(), 1) << " | " << fmt(sto.last(), 1) << " | "
     << fmt(stv.last(), 1) << " | " << fmt(ste.last(), 1) << " | ISOEMP lower |\n"
     << "| first update with ISOEMP below STOMP | " << crossover << " | | | | about 10 |\n"
     << "| mean deformation of the letter [cm] | " << fmt(iso.deviation_cm(), 2) << " | "
     << fmt(sto.deviation_cm(), 2) << " | " << fmt(stv.deviation_cm(), 2) << " | "
     << fmt(ste.deviation_cm(), 2) << " | ISOEMP less |\n\n"
     << "STOMP optimizes q_1:T directly: smooth clipped noise per joint over all T steps (sigma "
     << stomp.sigma << " rad), every sample saturated at the joint limits, started from the "
     << "IK tracking of the initial placement (ISOEMP's first clean roll-out: the same initial "
     << "conditions), with STOMP's own update: every time step weighs the roll-outs by its own "
     << "cost (the REPS weighting, per step). As in the paper, its cost is the scene's C_MP "
     << "computed on the FK path of the saturated joints: the dissimilarity v1 = "
     << base.weights.v1 << " between that path and the demonstration placed in W, the "
     << "collision and the via-points.\n\n"
     << "Why the start differs. ISOEMP pays w = " << base.weights.w << " per metre of IK "
     << "residual, STOMP v1 = " << base.weights.v1 << " per metre of the same miss (the part of "
     << "the letter out of reach), so ISOEMP starts " << order(iso.first(), sto.first())
     << " (the paper: higher). An earlier baseline of ours also charged STOMP w for that "
     << "distance (the third column): it then pays w + v1 for what ISOEMP pays w for and starts "
     << order(stv.first(), iso.first()) << " than ISOEMP, which is why our ISOEMP did not start "
     << "above STOMP. That was a modelling choice of ours; the paper's cost is now the default "
     << "(StompSettings::tracking_weight = 0).\n\n"
     << "Why the deformations differ. STOMP's collision cost goes from "
     << fmt(mean_of(sto.collision_first), 1) << " to " << fmt(mean_of(sto.collision_last), 1)
     << " (ISOEMP's to " << fmt(mean_of(iso.collision_last), 1) << "). STOMP cannot move the "
     << "letter into reach, only bend the joint path; ISOEMP moves the whole letter (theta_L) and "
     << "bends it (theta_S), paying v1 per metre of deformation against w per metre of residual, "
     << "so it trades deformation for reach at w / v1 = "
     << fmt(base.weights.w / base.weights.v1, 0) << ". ISOEMP ends "
     << order(iso.last(), sto.last()) << " (the paper: lower), with a "
     << "deformation " << size(iso.deviation_cm(), sto.deviation_cm())
     << " than STOMP's (the paper: smaller). With the distance also weighted w, STOMP keeps "
     << "close to the placed letter and deforms it " << fmt(stv.deviation_cm(), 2)
     << " cm: the earlier comparison, where ISOEMP deformed more, measured that variant.\n\n"
     << "With one weight per roll-out from its total cost (ISOEMP's update) STOMP goes from "
     << fmt(ste.first(), 1) << " to " << fmt(ste.last(), 1)
     << (ste.last() > ste.first() ? ", up" : "")
     << ": a weighted mean of smooth noise over the whole motion cannot clear the collision's "
        "few steps without moving all the others. STOMP's projection of the update through M "
        "(StompSettings::smooth_update) is off: built on the clipped covariance, M spans the "
        "whole motion, so it spreads a local update over all of it and shrinks it by its share "
        "of T. Absolute numbers depend on our letter, arm and noise scales, not the paper's.\n\n"
     << "ISOEMP solution (placement 0): ![isoemp](isoemp_final.png) STOMP solution: "
     << "![stomp](stomp_final.png)\n";
  cx.write("report.md", md.str());
  cx.write("results.json", r.dump(2) + "\n");

  std::ostringstream table;
  table << "letter-a                 initial    final  deform[cm]\n"
        << "ISOEMP                   " << fmt(iso.first(), 1) << "  " << fmt(iso.last(), 1) << "  "
        << fmt(iso.deviation_cm(), 2) << "\n"
        << "STOMP                    " << fmt(sto.first(), 1) << "  " << fmt(sto.last(), 1) << "  "
        << fmt(sto.deviation_cm(), 2) << "\n"
        << "STOMP (distance also xw) " << fmt(stv.first(), 1) << "  " << fmt(stv.last(), 1) << "  "
        << fmt(stv.deviation_cm(), 2) << "\n"
        << "STOMP (episodic update)  " << fmt(ste.first(), 1) << "  " << fmt(ste.last(), 1) << "  "
        << fmt(ste.deviation_cm(), 2) << "\n"
        << "paper: ISOEMP starts higher, below STOMP after ~10 updates (here: " << crossover
        << "), ends lower\n";
  return table.str();
}

}  // namespace isoemp
