// isoemp bench ik: our IK beside orocos-kdl's solvers, same targets, same process.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <random>

#include "commands.h"
#include "ik/ik_solver.h"
#include "ik/random_configuration.h"
#include "kinematics/forward_kinematics.h"
#include "kinematics/robot_model.h"

namespace isoemp::cli {
namespace {

struct CaseResult {
  std::string solver;
  std::string which;
  double success_percent = 0.0;
  double mean_us = 0.0;
  double median_us = 0.0;
};

// Success is judged the same way for every solver: the weighted residual it reached.
constexpr double kSuccessResidual = 1e-5;

// Times one solve per target; `seed_of(i, previous)` gives the start of solve i.
template <class SeedOf>
CaseResult run_case(IkSolver& solver, const std::string& name, const std::string& which,
                    const std::vector<Eigen::Isometry3d>& targets, const Eigen::VectorXd& q0,
                    SeedOf seed_of) {
  std::vector<double> us(targets.size());
  int successes = 0;
  IkResult result;
  result.q = q0;
  for (size_t i = 0; i < targets.size(); ++i) {
    const auto start = std::chrono::steady_clock::now();
    solver.solve(targets[i], seed_of(i, result.q), result);
    us[i] =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    successes += result.error_norm < kSuccessResidual ? 1 : 0;
  }
  CaseResult r{name, which, 100.0 * successes / targets.size(), 0, 0};
  for (double u : us) r.mean_us += u / us.size();
  std::nth_element(us.begin(), us.begin() + us.size() / 2, us.end());
  r.median_us = us[us.size() / 2];
  return r;
}

// Random case: every solve from its own random seed.
CaseResult run_random(IkSolver& solver, const std::string& name,
                      const std::vector<Eigen::Isometry3d>& targets,
                      const std::vector<Eigen::VectorXd>& seeds) {
  return run_case(
      solver, name, "random", targets, seeds.front(),
      [&](size_t i, const Eigen::VectorXd&) -> const Eigen::VectorXd& { return seeds[i]; });
}

// Warm case: each solve from the solver's own previous answer.
CaseResult run_warm(IkSolver& solver, const std::string& name,
                    const std::vector<Eigen::Isometry3d>& targets, const Eigen::VectorXd& q0) {
  return run_case(
      solver, name, "warm", targets, q0,
      [](size_t, const Eigen::VectorXd& previous) -> const Eigen::VectorXd& { return previous; });
}

// A smooth joint-space path inside the limits, kept off the zero configuration (where
// elbows and wrists of these arms stretch out into singularities) with a different frequency
// per joint, mapped through FK: consecutive targets are about a millimetre apart.
std::vector<Eigen::VectorXd> smooth_joint_path(const RobotModel& model, int count) {
  std::vector<Eigen::VectorXd> path(count, Eigen::VectorXd(model.dof()));
  for (int t = 0; t < count; ++t) {
    const double s = static_cast<double>(t) / (count - 1);
    for (int i = 0; i < model.dof(); ++i) {
      const Joint& j = model.joints()[i];
      const double lo = j.has_limits() ? j.lower : -M_PI;
      const double hi = j.has_limits() ? j.upper : M_PI;
      const double mid = 0.5 * (lo + hi);
      const double half = 0.5 * (hi - lo);
      const double centre = mid + (i % 2 == 0 ? 0.4 : -0.4) * half;
      const double amplitude = std::min(0.3 * half, 0.8);
      path[t][i] = centre + amplitude * std::sin(2.0 * M_PI * (1.0 + 0.5 * i) * s + 0.7 * i);
    }
  }
  return path;
}

void bench_ik(const std::string& urdf, const std::string& base, const std::string& tip,
              const std::string& mode, int count, std::uint64_t seed) {
  const RobotModel model = RobotModel::from_urdf_file(urdf, base, tip);
  IkOptions ours;
  ours.mode = mode == "position" ? IkMode::kPosition : IkMode::kPose;
  ours.tolerance = 1e-6;
  ours.max_iterations = 100;
  ours.restarts = 50;
  ours.seed = seed;
  IkOptions nr_jl = ours;  // KDL NR_JL as the issue sets it: maxiter 100, eps 1e-6
  nr_jl.restarts = 0;
  IkOptions lma = nr_jl;  // KDL LMA with its own defaults: eps 1e-5, maxiter 500
  lma.tolerance = 1e-5;
  lma.max_iterations = 500;

  std::mt19937_64 rng(seed);
  std::vector<Eigen::Isometry3d> random_targets(count);
  std::vector<Eigen::VectorXd> random_seeds(count, Eigen::VectorXd(model.dof()));
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < count; ++i) {
    random_configuration(model, rng, q);
    random_targets[i] = end_pose(model, q);
    random_configuration(model, rng, random_seeds[i]);
  }
  const std::vector<Eigen::VectorXd> path = smooth_joint_path(model, count);
  std::vector<Eigen::Isometry3d> path_targets(count);
  for (int i = 0; i < count; ++i) path_targets[i] = end_pose(model, path[i]);

  std::printf("isoemp bench ik: %s %s -> %s (%d DoF), %s mode, %d targets per case, seed %llu\n",
              urdf.c_str(), model.base_link().c_str(), model.tip_link().c_str(), model.dof(),
              mode.c_str(), count, static_cast<unsigned long long>(seed));
  std::printf(
      "success = weighted residual < %.0e; ours: tolerance 1e-6, max 100 iterations, "
      "up to 50 random restarts\n",
      kSuccessResidual);

  std::vector<CaseResult> rows;
  auto ours_solver = make_ik_solver(IkMethod::kLevenbergMarquardt, model, ours);
  auto lma_solver = make_ik_solver(IkMethod::kKdlLma, model, lma);
  std::unique_ptr<IkSolver> nr_jl_solver;
  if (ours.mode == IkMode::kPose) nr_jl_solver = make_ik_solver(IkMethod::kKdlNrJl, model, nr_jl);

  rows.push_back(run_warm(*ours_solver, "isoemp lm", path_targets, path[0]));
  if (nr_jl_solver) rows.push_back(run_warm(*nr_jl_solver, "kdl NR_JL", path_targets, path[0]));
  rows.push_back(run_warm(*lma_solver, "kdl LMA", path_targets, path[0]));
  rows.push_back(run_random(*ours_solver, "isoemp lm", random_targets, random_seeds));
  if (nr_jl_solver)
    rows.push_back(run_random(*nr_jl_solver, "kdl NR_JL", random_targets, random_seeds));
  rows.push_back(run_random(*lma_solver, "kdl LMA", random_targets, random_seeds));

  std::printf("%-10s %-7s %10s %12s %12s\n", "solver", "case", "success %", "mean us", "median us");
  for (const auto& r : rows) {
    std::printf("%-10s %-7s %10.2f %12.2f %12.2f\n", r.solver.c_str(), r.which.c_str(),
                r.success_percent, r.mean_us, r.median_us);
  }
  auto find = [&](const std::string& solver, const std::string& which) -> const CaseResult* {
    for (const auto& r : rows) {
      if (r.solver == solver && r.which == which) return &r;
    }
    return nullptr;
  };
  const CaseResult* ours_warm = find("isoemp lm", "warm");
  const CaseResult* ours_random = find("isoemp lm", "random");
  const CaseResult* peer_warm = nr_jl_solver ? find("kdl NR_JL", "warm") : find("kdl LMA", "warm");
  const CaseResult* peer_random = find("kdl LMA", "random");
  // Means weigh in the peers' failed solves, which run to their iteration caps; medians show
  // the typical solve.
  std::printf("by medians: warm=%.2f random=%.2f\n", peer_warm->median_us / ours_warm->median_us,
              peer_random->median_us / ours_random->median_us);
  std::printf("ratio warm=%.2f random=%.2f success=%.2f\n", peer_warm->mean_us / ours_warm->mean_us,
              peer_random->mean_us / ours_random->mean_us,
              std::min(ours_warm->success_percent, ours_random->success_percent));
}

}  // namespace

void add_bench_ik_command(CLI::App& bench) {
  auto* ik = bench.add_subcommand(
      "ik",
      "Our IK beside KDL's NR_JL and LMA: random poses from random seeds, and warm-started "
      "tracking of a smooth path. Last line: ratio warm=<KDL NR_JL us / ours us> "
      "random=<KDL LMA us / ours us> success=<ours %>");
  struct Options {
    std::string urdf, base, tip, mode = "pose";
    int count = 10000;
    std::uint64_t seed = 1;
  };
  auto opt = std::make_shared<Options>();
  ik->add_option("urdf", opt->urdf, "URDF file of the robot")->required();
  ik->add_option("--base", opt->base, "base link of the chain (default: the URDF root)");
  ik->add_option("--tip", opt->tip, "tip link (default: the leaf ending the longest chain)");
  ik->add_option("--mode", opt->mode, "pose (6D) or position (3D; KDL LMA is the only peer)")
      ->capture_default_str()
      ->check(CLI::IsMember({"pose", "position"}));
  ik->add_option("--count", opt->count, "targets per case")
      ->capture_default_str()
      ->check(CLI::Range(2, 10000000));
  ik->add_option("--seed", opt->seed, "random seed")->capture_default_str();
  ik->callback(
      [opt] { bench_ik(opt->urdf, opt->base, opt->tip, opt->mode, opt->count, opt->seed); });
}

}  // namespace isoemp::cli
