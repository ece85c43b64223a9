#pragma once

#include <string>
#include <vector>

namespace isoemp {

// The options of `isoemp bench scaling`: assets, output folder, updates, repeats, threads.
struct ScalingOptions {
  std::string assets;  // the shipped assets folder (its scenes/ are timed)
  std::string out;     // where scaling.csv and scaling.png go; "" writes nothing
  int updates = 5;     // per timed search
  int repeats = 5;     // each point is the median of this many searches
  int threads = 1;     // one thread: the algorithm's growth, not the machine's
  bool quick = false;  // two points per sweep, one repeat (a smoke test)
};

// One timed search.
struct ScalingPoint {
  std::string sweep;  // "T", "N", "rollouts" or "robot"
  std::string robot;
  int T = 0, N = 0, rollouts = 0, dof = 0;
  double seconds = 0.0;              // median over the repeats: the search alone
  double us_per_step = 0.0;          // seconds per roll-out step (one IK target)
  double iterations_per_step = 0.0;  // IK iterations per step, over every roll-out
};

// The timed points of `isoemp bench scaling` and the growth exponent fitted to each sweep.
struct ScalingStudy {
  std::vector<ScalingPoint> points;
  // time ~ x^k by least squares on the logarithms, for the sweeps T, N and rollouts.
  double k_T = 0.0, k_N = 0.0, k_rollouts = 0.0;
  std::string table;  // what the command prints
};

// Times the golf_lwr4 search (a few updates) while one thing varies at a time: T from 90 to
// 1440 samples (the demonstration resampled over its duration), the basis N from 10 to 80,
// the roll-outs from 10 to 120, and the robot (planar 3R on its letter A, SCARA, IRB 140 and
// LWR 4+ on their golf scenes). Writes out/scaling.csv and out/scaling.png (gnuplot).
// Throws Error when a scene cannot be loaded or gnuplot is missing.
ScalingStudy run_scaling_study(const ScalingOptions& options);

// The least-squares slope of log y against log x.
double fitted_exponent(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace isoemp
