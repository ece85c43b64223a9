// isoemp run: the ISOEMP search on a scene, headless, with results written atomically.
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "batch/scene_run.h"
#include "commands.h"
#include "cost/via_point_outcome.h"
#include "demonstration/demonstration_loader.h"
#include "dynamics/inverse_dynamics.h"
#include "dynamics/limits_verdict.h"
#include "headless_pictures.h"
#include "scene/scene.h"

namespace isoemp::cli {
namespace {

// A bar on a terminal, plain lines (every tenth of the run) otherwise.
class ProgressPrinter : public OptimizationObserver {
 public:
  // Why the search ended before its budget.
  static void print_stop(const Snapshot& s) {
    if (!s.converged) return;
    if (s.success) {
      std::fprintf(stderr, "success at update %d: cost below optimizer.min_total_cost\n", s.update);
    } else {
      std::fprintf(stderr, "converged at update %d: the best cost stopped improving\n", s.update);
    }
  }
  ProgressPrinter(int updates, bool quiet) : updates_(updates), quiet_(quiet), tty_(isatty(2)) {}
  void on_snapshot(const std::shared_ptr<const Snapshot>& s) override {
    if (quiet_) return;
    const CostBreakdown& c = s->cost;
    if (tty_) {
      const int width = 30;
      const int filled = updates_ > 0 ? width * s->update / updates_ : width;
      std::fprintf(
          stderr,
          "\r[%-*s] %d/%d  cost %.4g  (ik %.3g, dissimilarity %.3g, collision %.3g, via %.3g, "
          "limits %.3g)  ",
          width, std::string(filled, '#').c_str(), s->update, updates_, c.total, c.ik,
          c.dissimilarity, c.collision, c.via_point, c.limits);
      if (s->update == updates_ || s->converged) std::fprintf(stderr, "\n");
    } else if (updates_ < 10 || s->update % std::max(1, updates_ / 10) == 0 || s->converged ||
               s->update == updates_) {
      std::fprintf(
          stderr,
          "update %d/%d cost %.6g ik %.6g dissimilarity %.6g collision %.6g via_point %.6g "
          "limits %.6g\n",
          s->update, updates_, c.total, c.ik, c.dissimilarity, c.collision, c.via_point, c.limits);
    }
    print_stop(*s);
  }

 private:
  int updates_;
  bool quiet_;
  bool tty_;
};

}  // namespace

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run the ISOEMP search on a scene and write the results");
  struct Options {
    std::string scene, out;
    std::optional<std::uint64_t> seed;
    std::optional<int> updates, rollouts;
    int threads = 0;
    bool quiet = false;
    bool png = false;
    bool dynamics = false;
    int frames = 0;
    std::string size;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("scene", opt->scene, "scene JSON file")->required();
  cmd->add_option("--out", opt->out, "results folder (default: results/<scene name>/)");
  cmd->add_option("--seed", opt->seed, "random seed (overrides optimizer.seed)");
  cmd->add_option("--updates", opt->updates, "number of updates K (overrides optimizer.updates)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--rollouts", opt->rollouts,
                  "noisy roll-outs per update (overrides optimizer.rollouts)")
      ->check(CLI::Range(2, 100000));
  cmd->add_option("--threads", opt->threads, "worker threads (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", opt->quiet, "no progress output");
  cmd->add_flag("--dynamics", opt->dynamics,
                "after the run, replay the result in Bullet as isoemp check does");
  cmd->add_flag("--png", opt->png, "also draw the result into final.png (headless, OSMesa)");
  cmd->add_option("--frames", opt->frames,
                  "also draw N frames of the robot executing the result (frame_0000.png ...)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--size", opt->size,
                  "picture size WIDTHxHEIGHT for --png and --frames (default 1280x960)");
  cmd->callback([opt] {
    Scene scene = load_scene(opt->scene);
    if (opt->seed) scene.optimizer.seed = *opt->seed;
    if (opt->updates) scene.optimizer.updates = *opt->updates;
    if (opt->rollouts) scene.optimizer.rollouts = *opt->rollouts;
    const std::string out = opt->out.empty() ? "results/" + scene.name : opt->out;
    SceneRunOptions run;
    if (!opt->size.empty()) parse_size(opt->size, run.pictures);  // checked before the run
    run.threads = opt->threads;
    run.png = opt->png;
    run.frames = opt->frames;
    // What the C3D reader had to decide (e.g. counts claiming more frames than the file
    // holds), as `isoemp import` says it.
    if (scene.demonstration.options.format == "c3d") {
      const std::string file = scene.resolve(scene.demonstration.file);
      for (const std::string& w : inspect_capture(file, scene.demonstration.options).warnings) {
        std::fprintf(stderr, "%s: warning: %s\n", file.c_str(), w.c_str());
      }
    }
    if (opt->dynamics) {  // fail before the run
      const RobotModel model = RobotModel::from_urdf_file(
          scene.resolve(scene.robot.urdf), scene.robot.base_link, scene.robot.tip_link);
      InverseDynamics needs_inertials(model);
    }
    ProgressPrinter progress(scene.optimizer.updates, opt->quiet);
    run.observers = {&progress};
    const SceneRunResult run_result = run_scene(scene, out, run);
    const double seconds = run_result.seconds;
    const auto& history = run_result.history;
    const Snapshot& result = *run_result.result;
    const Snapshot& first = *history.front();
    const Snapshot& last = *history.back();
    if (!opt->quiet) {
      std::printf(
          "%s: cost %.6g -> %.6g (%s of %d updates) in %.2f s (%d threads); mean IK error "
          "%.4g m; results in %s/\n",
          scene.name.c_str(), first.cost.total, result.cost.total,
          result.update == last.update ? "the last"
                                       : ("update " + std::to_string(result.update)).c_str(),
          last.update, seconds, run_result.threads, result.e.mean(), out.c_str());
    }
    const Problem& problem = *run_result.problem;
    const DeliveredTrajectory& delivered = run_result.delivered;
    if (!opt->quiet) std::printf("%s: %s\n", scene.name.c_str(), timing_line(delivered).c_str());
    if (!delivered.infeasible.empty()) {
      std::fprintf(stderr, "%s: warning: %s; the path's own clock is delivered\n",
                   scene.name.c_str(), delivered.infeasible.c_str());
    }
    // The verdict of the timing the files were written with.
    const JointLimits& limits = problem.cost.joint_limits();
    if (!limits.empty()) {
      const LimitsVerdict verdict =
          limits_verdict(*problem.model, limits, delivered.timing.q, delivered.timing.dt);
      if (!verdict.executable) {
        std::fprintf(stderr, "%s: warning: the result %s (see summary.json \"limits\")\n",
                     scene.name.c_str(), verdict_text(*problem.model, verdict).c_str());
      }
    }
    // One line per via-point the robot does not pass (summary.json "via_points" has them all).
    const std::vector<ViaPoint>& vias = problem.cost.via_points();
    const auto outcomes = via_point_outcomes(vias, *problem.model, result.q, problem.dt, {});
    for (size_t i = 0; i < outcomes.size(); ++i) {
      if (outcomes[i].met) continue;
      std::fprintf(stderr,
                   "%s: warning: via_points[%zu] (t = %.3g s) missed by %.1f cm, more than its "
                   "tolerance of %.1f cm (see summary.json \"via_points\")\n",
                   scene.name.c_str(), i, outcomes[i].time, 100 * outcomes[i].miss_m,
                   100 * vias[i].tolerance);
    }
    if (opt->dynamics) check_dynamics_of(out, 1000.0, "");
  });
}

}  // namespace isoemp::cli
