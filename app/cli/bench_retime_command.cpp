// isoemp bench retime: the timing of the scene's delivered path (TOPP-RA on a grid), with and
// without torque constraints, beside the uniform slow-down it replaces; and the whole job.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "commands.h"
#include "common/error.h"
#include "dynamics/limits_verdict.h"
#include "optim/isoemp_optimizer.h"
#include "report/delivered_trajectory.h"
#include "scene/problem_builder.h"
#include "scene/scene.h"
#include "timing/retiming.h"

namespace isoemp::cli {
namespace {

template <class F>
double median_seconds(int repeats, F&& f) {
  std::vector<double> times;
  for (int k = 0; k < repeats; ++k) {
    const auto start = std::chrono::steady_clock::now();
    f();
    times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(times.begin(), times.begin() + repeats / 2, times.end());
  return times[repeats / 2];
}

}  // namespace

void add_bench_retime_command(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "retime",
      "The timing of the scene's delivered path: ours (velocity + acceleration, then with "
      "torque) beside the uniform slow-down (executable_time_scale), medians; and the whole "
      "job (search + timing + verdict)");
  struct Options {
    std::string scene = "scenes/golf_lwr4.json";
    int grid = 1000, repeats = 51, threads = 0;
  };
  auto opt = std::make_shared<Options>();
  cmd->footer("Example: isoemp bench retime scenes/golf_lwr4.json --grid 1000");
  cmd->add_option("scene", opt->scene, "scene JSON file (default: the main job's)")
      ->capture_default_str();
  cmd->add_option("--grid", opt->grid, "grid intervals (default 1000)")
      ->check(CLI::Range(10, 1000000))
      ->capture_default_str();
  cmd->add_option("--repeats", opt->repeats, "timings per figure, the median printed (default 51)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--threads", opt->threads, "worker threads of the search (default: per core)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([opt] {
    const Scene scene = load_scene(opt->scene);
    const auto problem = build_problem(scene);
    // The whole job as `isoemp run` does it, less the files: median of three.
    std::shared_ptr<const Snapshot> result;
    const double job = median_seconds(3, [&] {
      IsoempOptimizer optimizer(problem, opt->threads);
      optimizer.run();
      result = optimizer.result();
      const DeliveredTrajectory d = deliver(*problem, *result);
      limits_verdict(*problem->model, problem->cost.joint_limits(), d.timing.q, d.timing.dt);
    });
    const JointLimits& limits = problem->cost.joint_limits();
    if (limits.empty()) throw Error(opt->scene + ": limits: the bench needs limits.enabled true");
    const Eigen::MatrixXd& q = result->q;
    const int T = static_cast<int>(q.rows());
    std::printf("bench retime: %s, %d joints, T = %d, grid %d, medians of %d\n", scene.name.c_str(),
                problem->model->dof(), T, opt->grid, opt->repeats);
    TimingSettings settings = problem->timing;
    settings.grid = opt->grid;
    Retiming r;
    for (TimingMode mode : {TimingMode::kFastest, TimingMode::kFollow}) {
      settings.mode = mode;
      for (bool torque : {false, true}) {
        settings.torque = torque;
        const double s = median_seconds(
            opt->repeats, [&] { r = retime(q, problem->dt, *problem->model, limits, settings); });
        const LimitsVerdict v = limits_verdict(*problem->model, limits, r.q, r.dt);
        std::printf("  ours %-8s %-22s %8.3f ms  duration %.3f s (%.3gx the path's %.3g s), %s\n",
                    timing_mode_name(mode), torque ? "velocity+acc+torque" : "velocity+acc",
                    1e3 * s, r.duration, r.slowdown(), r.demonstrated_duration,
                    verdict_text(*problem->model, v).c_str());
      }
    }
    double scale = 0.0;
    const double uniform = median_seconds(std::max(1, opt->repeats / 10), [&] {
      scale = executable_time_scale(*problem->model, limits, q, problem->dt);
    });
    std::printf("  uniform slow-down (executable_time_scale) %8.3f ms  duration %.3f s (%.3gx)\n",
                1e3 * uniform, scale * problem->dt * (T - 1), scale);
    settings.mode = TimingMode::kFastest;
    settings.torque = false;
    const double ours = median_seconds(
        opt->repeats, [&] { r = retime(q, problem->dt, *problem->model, limits, settings); });
    std::printf("  target: <= 2 ms for velocity+acc (%s); job (search + timing + verdict) %.3f s\n",
                ours <= 2e-3 ? "met" : "missed", job);
    std::printf("ratio uniform=%.3g duration=%.3g\n", uniform / ours,
                scale * problem->dt * (T - 1) / r.duration);
  });
}

}  // namespace isoemp::cli
