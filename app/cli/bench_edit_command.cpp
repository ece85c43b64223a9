// isoemp bench edit: the editor's frame time while the search runs (target: >= 60 fps at
// 1280 x 800 on llvmpipe).
#include <cstdio>

#include "commands.h"
#include "editor_loop.h"
#include "headless_pictures.h"

namespace isoemp::cli {

void add_bench_edit_command(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "edit", "Editor frame times (OSMesa) idle and while optimizing, and updates per second");
  struct Options {
    std::string scene, size = "1280x800";
    int frames = 120, threads = 0;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("scene", opt->scene, "scene JSON file")->required();
  cmd->add_option("--size", opt->size, "WIDTHxHEIGHT (default 1280x800)");
  cmd->add_option("--frames", opt->frames, "frames measured per phase (default 120)")
      ->check(CLI::Range(5, 100000));
  cmd->add_option("--threads", opt->threads, "search threads (default: one per core but one)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([opt] {
    PictureOptions size;
    parse_size(opt->size, size);
    const auto r =
        editor::bench_editor(opt->scene, size.width, size.height, opt->frames, opt->threads);
    std::printf("isoemp bench edit: %s at %dx%d, %d frames per phase, %d search thread(s)\n",
                opt->scene.c_str(), size.width, size.height, r.frames, r.threads);
    std::printf("renderer: %s\n", r.renderer.c_str());
    std::printf(
        "| phase | median ms | p90 ms | fps (median) | updates/s |\n|---|---|---|---|---|\n");
    std::printf("| idle | %.2f | %.2f | %.1f | 0 |\n", r.idle_median_ms, r.idle_p90_ms,
                1000.0 / r.idle_median_ms);
    std::printf("| optimizing | %.2f | %.2f | %.1f | %.1f |\n", r.searching_median_ms,
                r.searching_p90_ms, 1000.0 / r.searching_median_ms, r.updates_per_second);
    const double fps = 1000.0 / r.searching_median_ms;
    std::printf("ratio optimizing/idle=%.2f fps=%.1f updates_per_second=%.1f target_60fps=%s\n",
                r.searching_median_ms / r.idle_median_ms, fps, r.updates_per_second,
                fps >= 60.0 ? "met" : "missed");
  });
}

}  // namespace isoemp::cli
