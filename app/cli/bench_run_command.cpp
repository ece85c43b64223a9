// isoemp bench run: the scene's optimization with our IK, with KDL's in its place, and with
// the paper's Algorithm 1, in one process.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>

#include "commands.h"
#include "core_affinity.h"
#include "cost/cost_model.h"
#include "cost/via_point_outcome.h"
#include "ik/ik_solver.h"
#include "kinematics/forward_kinematics.h"
#include "optim/isoemp_optimizer.h"
#include "optim/rollout.h"
#include "scene/problem_builder.h"
#include "scene/scene.h"

namespace isoemp::cli {
namespace {

struct Timed {
  std::string label;
  double seconds = 0.0;
  double final_cost = 0.0;
  double mean_ik_error = 0.0;
  int threads = 0;
  int samples = 0;
  std::vector<ViaPointOutcome> via_points;  // of the delivered result, on the robot's FK path
};

Timed time_run(const std::string& label, std::shared_ptr<Problem> problem, int threads) {
  const auto start = std::chrono::steady_clock::now();
  IsoempOptimizer optimizer(problem, threads);
  const std::shared_ptr<const Snapshot> last = optimizer.run();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Snapshot& result = *optimizer.result();
  return {
      label,
      seconds,
      last->cost.total,
      last->e.mean(),
      optimizer.threads(),
      static_cast<int>(problem->X_H.rows()),
      via_point_outcomes(problem->cost.via_points(), *problem->model, result.q, problem->dt, {})};
}

}  // namespace

void add_bench_run_command(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "run",
      "The scene's optimization three ways: our IK, KDL's in its place (NR_JL in pose mode, "
      "LMA in position mode), the paper's Algorithm 1; with obstacles also path against arm "
      "collision mode. Last line: ratio kdl=<KDL s / ours s> "
      "paper=<Algorithm-1 s / ours s> threads=<J>");
  struct Options {
    std::string scene;
    std::optional<int> updates, rollouts;
    int threads = 0;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("scene", opt->scene, "scene JSON file")->required();
  cmd->add_option("--updates", opt->updates, "override optimizer.updates")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--rollouts", opt->rollouts, "override optimizer.rollouts")
      ->check(CLI::Range(2, 100000));
  cmd->add_option("--threads", opt->threads, "worker threads (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([opt] {
    Scene scene = load_scene(opt->scene);
    if (opt->updates) scene.optimizer.updates = *opt->updates;
    if (opt->rollouts) scene.optimizer.rollouts = *opt->rollouts;
    const IkMethod kdl = scene.ik.mode == IkMode::kPose ? IkMethod::kKdlNrJl : IkMethod::kKdlLma;
    std::vector<Timed> rows;
    for (IkMethod method : {IkMethod::kLevenbergMarquardt, kdl, IkMethod::kPaperAlgorithm1}) {
      scene.ik.method = method;
      rows.push_back(time_run(ik_method_name(method), build_problem(scene), opt->threads));
    }
    // Ours on one thread against ours on all: medians of three runs each, interleaved so that
    // the machine's other load weighs on both alike. The same seed must give the same result
    // on any number of threads.
    scene.ik.method = IkMethod::kLevenbergMarquardt;
    const auto ours = build_problem(scene);
    // When J is the number of usable cores, one thread pinned to each core, alone and then
    // all side by side (one independent single-thread run per core): J threads can at best
    // do what J independent runs do at once. Alone, a virtual machine's cores can differ in
    // speed; side by side, one can also slow the other (a shared physical core, the host).
    const std::vector<int> cores = usable_cores();
    bool per_core = rows[0].threads > 1 && rows[0].threads == static_cast<int>(cores.size());
    std::vector<double> one, all;
    std::vector<std::vector<double>> pinned(per_core ? cores.size() : 0);
    std::vector<std::vector<double>> side_by_side(pinned.size());
    bool same_result = true;
    for (int i = 0; i < 3; ++i) {
      const Timed a = time_run("", ours, 1);
      const Timed b = i == 0 ? rows[0] : time_run("", ours, opt->threads);
      one.push_back(a.seconds);
      all.push_back(b.seconds);
      same_result =
          same_result && a.final_cost == rows[0].final_cost && b.final_cost == rows[0].final_cost;
      for (size_t c = 0; c < pinned.size(); ++c) {
        per_core = per_core && run_on_core(cores[c], [&] {
                     pinned[c].push_back(time_run("", ours, 1).seconds);
                   });
      }
      if (per_core) {
        std::vector<std::thread> runs;
        std::vector<char> pinned_ok(cores.size(), 0);
        for (size_t c = 0; c < cores.size(); ++c) {
          runs.emplace_back([&, c] {
            pinned_ok[c] = run_on_core(
                cores[c], [&] { side_by_side[c].push_back(time_run("", ours, 1).seconds); });
          });
        }
        for (std::thread& t : runs) t.join();
        for (char ok : pinned_ok) per_core = per_core && ok;
      }
    }
    std::sort(one.begin(), one.end());
    std::sort(all.begin(), all.end());
    // Ours in the table and the ratios: the median of its three J-thread runs, the first of
    // them the table's own. A single run of under a second swings with the machine's other
    // load; KDL's and Algorithm 1's runs last a hundred times longer and average it out.
    rows[0].seconds = all[1];
    // One thread's time: the unpinned runs' median, or the faster core's pinned median when
    // that is less (unpinned runs may land on a slow core and flatter the speed-up).
    double single = one[1];
    std::string single_where;
    std::string cores_line;
    if (per_core) {
      // Runs per second of all cores together, and each core's median time.
      const auto add_up = [&](std::vector<std::vector<double>>& seconds, double& throughput) {
        std::string part;
        for (size_t c = 0; c < seconds.size(); ++c) {
          std::sort(seconds[c].begin(), seconds[c].end());
          throughput += 1.0 / seconds[c][1];
          char text[48];
          std::snprintf(text, sizeof text, "%s %d: %.3f s", c == 0 ? " core" : ", core", cores[c],
                        seconds[c][1]);
          part += text;
        }
        return part;
      };
      double alone = 0.0, together = 0.0;
      cores_line = "cores: one thread pinned to each core takes, alone," + add_up(pinned, alone);
      cores_line += "; side by side," + add_up(side_by_side, together);
      for (size_t c = 0; c < pinned.size(); ++c) {
        if (pinned[c][1] < single) {
          single = pinned[c][1];
          single_where = ", one thread on core " + std::to_string(cores[c]);
        }
      }
      const double ceiling = single * together;
      char tail[200];
      std::snprintf(tail, sizeof tail,
                    " (medians of 3): %d threads can reach %.2fx here (%.2fx if the cores did "
                    "not slow each other), the run got %.0f %% of it\n",
                    rows[0].threads, ceiling, single * alone, 100.0 * single / all[1] / ceiling);
      cores_line += tail;
    }
    // Whole-arm against end-effector-path collision: both cost models evaluated on the same
    // roll-outs (the final one of our run, repeated), so that the figure measures the check
    // itself and not the different paths two searches would take.
    std::optional<double> arm_share;
    std::string arm_line;
    // Only for scenes meant for arm mode: a path-mode scene may hold obstacles that stand for
    // the robot's own body (the golf scenes' column), which every link would then hit.
    if (!scene.obstacles.empty() && scene.collision.mode == Scene::Collision::Mode::kArm) {
      scene.ik.method = IkMethod::kLevenbergMarquardt;
      scene.collision.mode = Scene::Collision::Mode::kPath;
      const auto path_problem = build_problem(scene);
      scene.collision.mode = Scene::Collision::Mode::kArm;
      const auto arm_problem = build_problem(scene);
      IsoempOptimizer optimizer(path_problem, opt->threads);
      const auto start = std::chrono::steady_clock::now();
      const std::shared_ptr<const Snapshot> last = optimizer.run();
      const double path_seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      // The joint frames of every step, as the IK tracking keeps them for arm mode.
      std::vector<Eigen::Isometry3d> frames;
      KinematicsWorkspace ws(*arm_problem->model);
      for (Eigen::Index t = 0; t < last->q.rows(); ++t) {
        forward_kinematics(*arm_problem->model, last->q.row(t).transpose(), ws);
        frames.insert(frames.end(), ws.joint_frames.begin(), ws.joint_frames.end());
      }
      const TrajectoryView view{path_problem->X_H, last->X_D, last->X_W, last->q, last->e, &frames};
      auto seconds_per_evaluation = [&](const Problem& p) {
        const int repeats = 200;
        const auto t0 = std::chrono::steady_clock::now();
        volatile double sink = 0.0;  // keeps the evaluations from being optimized away
        for (int i = 0; i < repeats; ++i) sink = sink + p.cost.evaluate(view).collision;
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
               repeats;
      };
      const double added =
          seconds_per_evaluation(*arm_problem) - seconds_per_evaluation(*path_problem);
      const double rollouts = (scene.optimizer.rollouts + 1.0) * scene.optimizer.updates + 1.0;
      arm_share = added * rollouts / optimizer.threads() / path_seconds;
      char line[200];
      std::snprintf(
          line, sizeof line,
          "collision: arm mode adds %.1f us per roll-out over path mode, %+.0f %% of the %.3f s "
          "path-mode run\n",
          1e6 * added, 100.0 * *arm_share, path_seconds);
      arm_line = line;
    }
    // The price of the limits term (v4): the cost with and without it on the scene's first
    // roll-out, repeated, against our run's time per roll-out.
    std::string limits_line;
    {
      scene.ik.method = IkMethod::kLevenbergMarquardt;
      const auto problem = build_problem(scene);
      if (!problem->cost.joint_limits().empty() && problem->cost.weights().v4 != 0.0) {
        RolloutWorkspace ws(*problem);
        Rollout r;
        run_rollout(*problem, problem->theta0, 1, ws, r);
        CostModel without = problem->cost;
        CostWeights w = without.weights();
        w.v4 = 0.0;
        without.set_weights(w);
        const TrajectoryView view{problem->X_H, r.X_D, r.X_W, r.ik.q, r.ik.e};
        auto seconds_per_evaluation = [&](const CostModel& cost) {
          const int repeats = 200;
          const auto t0 = std::chrono::steady_clock::now();
          volatile double sink = 0.0;  // keeps the evaluations from being optimized away
          for (int i = 0; i < repeats; ++i) sink = sink + cost.evaluate(view).total;
          return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                 repeats;
        };
        const double added =
            seconds_per_evaluation(problem->cost) - seconds_per_evaluation(without);
        const double rollouts = (scene.optimizer.rollouts + 1.0) * scene.optimizer.updates + 1.0;
        const double share = added * rollouts / rows[0].threads / rows[0].seconds;
        char line[200];
        std::snprintf(line, sizeof line,
                      "limits: the v4 term adds %.1f us per roll-out, %+.1f %% of the %.3f s run\n",
                      1e6 * added, 100.0 * share, rows[0].seconds);
        limits_line = line;
      }
    }
    const int threads = rows[0].threads;
    std::printf("isoemp bench run: %s, %d updates x %d roll-outs, T = %d, %d threads\n",
                scene.name.c_str(), scene.optimizer.updates, scene.optimizer.rollouts,
                rows[0].samples, threads);
    std::printf("%-10s %10s %14s %18s\n", "ik", "seconds", "final cost", "mean IK error m");
    for (const Timed& r : rows) {
      std::printf("%-10s %10.3f %14.6g %18.6g\n", r.label.c_str(), r.seconds, r.final_cost,
                  r.mean_ik_error);
    }
    // Whether each IK's delivered result passes the via-points (on its FK path).
    const std::vector<ViaPoint>& vias = ours->cost.via_points();
    for (size_t v = 0; v < vias.size(); ++v) {
      std::printf("via_points[%zu] (t = %.3g s, tolerance %.1f cm) missed by", v, vias[v].time,
                  100 * vias[v].tolerance);
      for (const Timed& r : rows) {
        const ViaPointOutcome& o = r.via_points[v];
        std::printf("%s %s %.2f cm (%s)", &r == &rows[0] ? "" : ",", r.label.c_str(),
                    100 * o.miss_m, o.met ? "met" : "NOT met");
      }
      std::printf("\n");
    }
    std::printf("%s", arm_line.c_str());
    std::printf("%s", limits_line.c_str());
    std::printf("threads: 1 -> %d speed-up %.2fx (medians of 3: %.3f s -> %.3f s%s; %s)\n", threads,
                single / all[1], single, all[1], single_where.c_str(),
                same_result ? "same final cost" : "FINAL COSTS DIFFER");
    std::printf("%s", cores_line.c_str());
    std::printf("ratio kdl=%.2f paper=%.2f threads=%d\n", rows[1].seconds / rows[0].seconds,
                rows[2].seconds / rows[0].seconds, threads);
  });
}

}  // namespace isoemp::cli
