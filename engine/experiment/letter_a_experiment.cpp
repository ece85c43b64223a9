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

std::string run_letter_a_experiment(const ExperimentContext& cx) {
  const bool quick = cx.options.quick;
  const int placements = quick ? 3 : 25;
  Scene base = cx.scene("letter_a_planar3r.json");
  if (quick) {
    base.optimizer.updates = 6;
    base.optimizer.rollouts = 8;
  }
  const int K = base.optimizer.updates;
  // Main baseline: the FK-to-demonstration distance weighted as the dissimilarity (v1); the
  // variant weighs it as ISOEMP weighs the IK residual (w).
  StompSettings stomp;
  stomp.sigma = 0.01;  // rad: a tip motion of about ISOEMP's shape noise
  StompSettings stomp_w = stomp;
  stomp_w.distance_weight = base.weights.w;

  // Placements around the scene's: the letter stays partly out of reach and near the circle.
  std::mt19937_64 rng(cx.options.seed);
  std::uniform_real_distribution<double> shift(-0.05, 0.05), turn(-0.2, 0.2);
  std::vector<std::vector<double>> iso(K + 1), sto(K + 1), stw(K + 1);
  std::vector<double> iso_dev, sto_dev, stw_dev;
  for (int k = 0; k < placements; ++k) {
    Scene s = base;
    s.location.xyz.x() += shift(rng);
    s.location.xyz.y() += shift(rng);
    s.location.rpy.z() += turn(rng);
    s.optimizer.seed = cx.options.seed * 1000 + k;
    const IsoempRun a = run_isoemp(s, cx.options.threads);
    StompOptimizer b(build_problem(s), stomp, cx.options.threads);
    b.run();
    StompOptimizer c(build_problem(s), stomp_w, cx.options.threads);
    c.run();
    for (int u = 0; u <= K; ++u) {
      // A converged search ends early: its last cost stands for the rest.
      iso[u].push_back(a.history[std::min<size_t>(u, a.history.size() - 1)]->cost.total);
      sto[u].push_back(b.history()[std::min<size_t>(u, b.history().size() - 1)]->cost.total);
      stw[u].push_back(c.history()[std::min<size_t>(u, c.history().size() - 1)]->cost.total);
    }
    iso_dev.push_back(mean_deviation(*a.problem, *a.history.back()));
    sto_dev.push_back(mean_deviation(b.problem(), *b.history().back()));
    stw_dev.push_back(mean_deviation(c.problem(), *c.history().back()));
    if (k == 0) {
      // Nearly from above: the letter is planar.
      cx.picture(*a.problem, *a.history.back(), "isoemp_final", 1.3);
      cx.picture(b.problem(), *b.history().back(), "stomp_final", 1.3);
    }
  }

  nlohmann::json r;
  std::ostringstream csv, dat;
  csv << "update,isoemp_mean,isoemp_std,stomp_mean,stomp_std,stomp_w_mean,stomp_w_std\n";
  int crossover = -1;
  for (int u = 0; u <= K; ++u) {
    const double im = mean_of(iso[u]), is = std_of(iso[u]);
    const double sm = mean_of(sto[u]), ss = std_of(sto[u]);
    r["isoemp_mean"].push_back(im);
    r["isoemp_std"].push_back(is);
    r["stomp_mean"].push_back(sm);
    r["stomp_std"].push_back(ss);
    r["stomp_w_mean"].push_back(mean_of(stw[u]));
    r["stomp_w_std"].push_back(std_of(stw[u]));
    if (crossover < 0 && im < sm) crossover = u;
    csv << u << "," << im << "," << is << "," << sm << "," << ss << "," << mean_of(stw[u]) << ","
        << std_of(stw[u]) << "\n";
    dat << u << " " << im << " " << is << " " << sm << " " << ss << " " << mean_of(stw[u]) << "\n";
  }
  const double iso_final = mean_of(iso[K]), sto_final = mean_of(sto[K]);
  r["isoemp_final_mean"] = iso_final;
  r["stomp_final_mean"] = sto_final;
  r["isoemp_final_std"] = std_of(iso[K]);
  r["stomp_final_std"] = std_of(sto[K]);
  r["stomp_w_final_mean"] = mean_of(stw[K]);
  r["stomp_w_deviation_cm"] = 100 * mean_of(stw_dev);
  r["stomp_sigma_rad"] = stomp.sigma;
  r["first_update_isoemp_below"] = crossover;
  r["isoemp_deviation_cm"] = 100 * mean_of(iso_dev);
  r["stomp_deviation_cm"] = 100 * mean_of(sto_dev);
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
               "'' u 1:4 w l lw 2 lc rgb '#c0392b' t 'STOMP (distance x v1)', "
               "'' u 1:6 w l lw 2 dt 2 lc rgb '#c0392b' t 'STOMP (distance x w), mean'",
           {{"c.dat", dat.str()}});

  const double stw_final = mean_of(stw[K]);
  std::ostringstream md;
  md << "# letter-a: ISOEMP against STOMP (paper Fig. 4-5)\n\n"
     << "Planar 3R, the letter \"a\" from " << placements << " random initial placements (x, y "
     << "+-5 cm, yaw +-0.2 rad around the scene's), " << K << " updates of "
     << base.optimizer.rollouts << " roll-outs each for every method" << (quick ? " (--quick)" : "")
     << ".\n\n![cost](cost.png)\n\n"
     << "| | ISOEMP | STOMP (distance x v1) | STOMP (distance x w) | paper |\n"
     << "| --- | --- | --- | --- | --- |\n"
     << "| initial mean cost | " << fmt(mean_of(iso[0]), 1) << " | " << fmt(mean_of(sto[0]), 1)
     << " | " << fmt(mean_of(stw[0]), 1) << " | ISOEMP higher |\n"
     << "| final mean cost | " << fmt(iso_final, 1) << " | " << fmt(sto_final, 1) << " | "
     << fmt(stw_final, 1) << " | ISOEMP lower |\n"
     << "| first update with ISOEMP below STOMP (v1) | " << crossover << " | | | about 10 |\n"
     << "| mean deformation of the letter [cm] | " << fmt(100 * mean_of(iso_dev), 2) << " | "
     << fmt(100 * mean_of(sto_dev), 2) << " | " << fmt(100 * mean_of(stw_dev), 2)
     << " | ISOEMP less |\n\n"
     << "STOMP optimizes q_1:T directly (smooth clipped noise per joint over all T steps, sigma "
     << stomp.sigma << " rad, joints saturated at the limits), starting from the IK tracking of "
     << "the initial placement. Its cost is the scene's collision term on the FK path plus the "
     << "distance between the FK path and the demonstration placed in W (the deformation above; "
     << "for ISOEMP the deformation is mean ||X_H - X_D||), with no IK term. The paper does not "
     << "state that distance's weight, so both are run: weighted like ISOEMP's dissimilarity "
     << "(v1 = " << base.weights.v1 << ", the baseline in results.json) STOMP starts far lower, "
     << "since ISOEMP pays w = " << base.weights.w << " for the same IK residual, but it also "
     << "ends lower here, the paper's crossover does not appear; weighted like ISOEMP's IK term "
     << "(w) both start alike (they differ only by where collision is measured) and STOMP, which "
     << "cannot move the letter into reach, stays high while ISOEMP ends far lower, as in the "
     << "paper. Absolute numbers depend on our letter, arm and noise scales, not the paper's.\n\n"
     << "ISOEMP solution (placement 0): ![isoemp](isoemp_final.png) STOMP (v1) solution: "
     << "![stomp](stomp_final.png)\n";
  cx.write("report.md", md.str());
  cx.write("results.json", r.dump(2) + "\n");

  std::ostringstream table;
  table << "letter-a            initial    final  deform[cm]\n"
        << "ISOEMP              " << fmt(mean_of(iso[0]), 1) << "  " << fmt(iso_final, 1) << "  "
        << fmt(100 * mean_of(iso_dev), 2) << "\n"
        << "STOMP (dist x v1)   " << fmt(mean_of(sto[0]), 1) << "  " << fmt(sto_final, 1) << "  "
        << fmt(100 * mean_of(sto_dev), 2) << "\n"
        << "STOMP (dist x w)    " << fmt(mean_of(stw[0]), 1) << "  " << fmt(stw_final, 1) << "  "
        << fmt(100 * mean_of(stw_dev), 2) << "\n"
        << "paper: ISOEMP starts higher, below STOMP after ~10 updates (here vs v1: " << crossover
        << "), ends lower\n";
  return table.str();
}

}  // namespace isoemp
