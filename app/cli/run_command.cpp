// isoemp run: the ISOEMP search on a scene, headless, with results written atomically.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "headless_pictures.h"
#include "optim/isoemp_optimizer.h"
#include "report/output_folder.h"
#include "report/result_writer.h"
#include "scene/problem_builder.h"
#include "scene/scene.h"

namespace isoemp::cli {
namespace {

// A bar on a terminal, plain lines (every tenth of the run) otherwise.
class ProgressPrinter : public OptimizationObserver {
 public:
  ProgressPrinter(int updates, bool quiet) : updates_(updates), quiet_(quiet), tty_(isatty(2)) {}
  void on_snapshot(const std::shared_ptr<const Snapshot>& s) override {
    if (quiet_) return;
    const CostBreakdown& c = s->cost;
    if (tty_) {
      const int width = 30;
      const int filled = updates_ > 0 ? width * s->update / updates_ : width;
      std::fprintf(
          stderr,
          "\r[%-*s] %d/%d  cost %.4g  (ik %.3g, dissimilarity %.3g, collision %.3g, via %.3g)  ",
          width, std::string(filled, '#').c_str(), s->update, updates_, c.total, c.ik,
          c.dissimilarity, c.collision, c.via_point);
      if (s->update == updates_ || s->converged) std::fprintf(stderr, "\n");
    } else if (updates_ < 10 || s->update % std::max(1, updates_ / 10) == 0 || s->converged ||
               s->update == updates_) {
      std::fprintf(
          stderr,
          "update %d/%d cost %.6g ik %.6g dissimilarity %.6g collision %.6g via_point %.6g\n",
          s->update, updates_, c.total, c.ik, c.dissimilarity, c.collision, c.via_point);
    }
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
    const std::shared_ptr<Problem> problem = build_problem(scene);
    const std::string out = opt->out.empty() ? "results/" + scene.name : opt->out;
    PictureOptions pictures;  // checked before the run, not after it
    if (!opt->size.empty()) parse_size(opt->size, pictures);
    // Before the search: a --out that cannot take results, or is being written by another
    // run, fails now rather than after minutes of work (the lock is held until we are done).
    const OutputFolderLock lock(out);

    const auto start = std::chrono::steady_clock::now();
    IsoempOptimizer optimizer(problem, opt->threads);
    ProgressPrinter progress(scene.optimizer.updates, opt->quiet);
    optimizer.add_observer(&progress);
    optimizer.run();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_results(out, {scene, *problem, optimizer.history(), seconds});
    if (opt->png || opt->frames > 0) {
      if (opt->png)
        write_picture(*problem, *optimizer.history().back(), pictures, out + "/final.png");
      if (opt->frames > 0)
        write_frames(*problem, *optimizer.history().back(), pictures, opt->frames, out);
    }
    const Snapshot& first = *optimizer.history().front();
    const Snapshot& last = *optimizer.history().back();
    if (!opt->quiet) {
      std::printf(
          "%s: cost %.6g -> %.6g after %d updates in %.2f s (%d threads); mean IK error %.4g m; "
          "results in %s/\n",
          scene.name.c_str(), first.cost.total, last.cost.total, last.update, seconds,
          optimizer.threads(), last.e.mean(), out.c_str());
    }
  });
}

}  // namespace isoemp::cli
