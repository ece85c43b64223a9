// isoemp edit: the interactive editor, or (--headless / --png) a screenshot of it.
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "common/error.h"
#include "editor_loop.h"
#include "editor_script.h"
#include "headless_pictures.h"
#include "report/output_folder.h"
#include "scene/scene.h"
#include "shipped_assets.h"

namespace isoemp::cli {

void add_edit_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "edit", "Open the interactive editor (GLFW window), or draw it headless into a PNG");
  struct Options {
    std::string scene, png, size, script;
    bool headless = false;
    int updates = 0, threads = 0;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("scene", opt->scene, "scene JSON file to open");
  cmd->add_flag("--headless", opt->headless,
                "draw into an OSMesa buffer (no display needed); needs --png");
  cmd->add_option("--png", opt->png,
                  "save the whole editor (view and panels) to this PNG once the K updates of "
                  "--updates are shown, then exit");
  cmd->add_option(
      "--script", opt->script,
      "run a script of user actions (docs/editor.md: Scripted editor sessions), then exit; "
      "exit 1 at the first failed line");
  cmd->add_option("--size", opt->size, "window size WIDTHxHEIGHT (default 1280x800)");
  cmd->add_option("--updates", opt->updates, "with --png: updates K to run first")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", opt->threads, "search threads (default: one per core but one)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([opt] {
    if (opt->headless && opt->png.empty() && opt->script.empty())
      throw Error("--headless: needs --png OUT.png or --script FILE");
    if (!opt->script.empty() && !opt->png.empty())
      throw Error("--script: not with --png (a script takes its own screenshots)");
    if (opt->updates > 0 && opt->png.empty())
      throw Error("--updates: only with --png (in the window, press Run)");
    editor::EditorLaunch launch;
    PictureOptions size;
    size.width = 1280;
    size.height = 800;
    if (!opt->size.empty()) parse_size(opt->size, size);
    launch.width = size.width;
    launch.height = size.height;
    launch.headless = opt->headless;
    launch.png = opt->png;
    launch.updates = opt->updates;
    launch.options.threads = opt->threads;
    launch.script = opt->script;
    const bool unattended = !opt->png.empty() || !opt->script.empty();
    launch.options.interactive = !unattended;
    launch.options.fast_motion = !unattended;  // screenshots are always smooth
    launch.options.assets_dir = shipped_assets_dir();
    if (!opt->scene.empty()) {
      // A screenshot of a scene that cannot be read is an error, not a picture of one.
      if (!launch.options.interactive) load_scene(opt->scene);
      launch.options.scene = opt->scene;
    }
    if (!opt->png.empty()) check_output_file(opt->png, "--png");
    try {
      editor::run_editor(launch);
    } catch (const editor::ScriptFailure& f) {
      std::cerr << "isoemp: " << f.message << "\n";
      throw CLI::RuntimeError(1);
    } catch (const Error& e) {
      if (launch.headless || std::string(e.what()).rfind("cannot open a window", 0) != 0) throw;
      throw Error(std::string(e.what()) + " (without a display: --headless --png OUT.png)");
    }
  });
}

}  // namespace isoemp::cli
