// isoemp render: a picture of a scene, or of a result, without any display (OSMesa).
#include "commands.h"
#include "headless_pictures.h"
#include "number_list.h"
#include "optim/rollout.h"
#include "report/delivered_trajectory.h"
#include "report/output_folder.h"
#include "report/result_reader.h"
#include "scene/problem_builder.h"
#include "scene/scene.h"

namespace isoemp::cli {

void add_render_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("render", "Draw a scene (or a result of isoemp run) into a PNG, headless");
  struct Options {
    std::string scene, png, result, size, camera;
    double time = -1.0;
    int ghosts = 0;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("scene", opt->scene, "scene JSON file")->required();
  cmd->add_option("--png", opt->png, "output PNG file")->required();
  cmd->add_option("--result", opt->result,
                  "results folder of isoemp run to draw (default: the scene's initial guess, one "
                  "clean roll-out)");
  cmd->add_option("--time", opt->time,
                  "pose the robot at this time [s] (with --result: of its delivered timing; "
                  "default: the end)")
      ->check(finite_number());
  cmd->add_option("--size", opt->size, "image size WIDTHxHEIGHT (default 1280x960)");
  cmd->add_option("--camera", opt->camera,
                  "azimuth,elevation,distance[,tx,ty,tz] in degrees and metres (default: frame "
                  "everything)");
  cmd->add_option("--ghosts", opt->ghosts, "semi-transparent robot poses spread over the motion")
      ->check(CLI::Range(0, 100));
  cmd->callback([opt] {
    const Scene scene = load_scene(opt->scene);
    const auto problem = build_problem(scene);
    check_output_file(opt->png, "--png");  // before the drawing, after the inputs
    PictureOptions options;
    if (!opt->size.empty()) parse_size(opt->size, options);
    if (!opt->camera.empty()) options.camera = parse_camera(opt->camera);
    options.frame.time = opt->time;
    options.frame.ghosts = opt->ghosts;
    Snapshot snapshot;
    DeliveredTrajectory delivered;
    if (!opt->result.empty()) {
      snapshot = read_results(opt->result, *problem);
      delivered = deliver(*problem, snapshot);  // the same timing as the folder's
      options.frame.clock = &delivered.timing.clock;
    } else {
      RolloutWorkspace workspace(*problem);
      Rollout clean;
      run_rollout(*problem, problem->theta0, derive_seed(problem->optimizer.seed, 0, ~0ull),
                  workspace, clean);
      snapshot = to_snapshot(std::move(clean));
    }
    write_picture(*problem, snapshot, options, opt->png);
  });
}

}  // namespace isoemp::cli
