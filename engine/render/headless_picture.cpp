#include "render/headless_picture.h"

#include <cstdio>

#include "render/gl_context.h"
#include "render/renderer.h"

namespace isoemp {

OrbitCamera picture_camera(const Problem& problem, const Snapshot& snapshot,
                           const PictureOptions& options) {
  if (options.camera) return *options.camera;
  FrameOptions all = options.frame;
  all.ghosts = 6;  // frame the robot over the whole motion, not one pose
  return OrbitCamera::fitting(make_render_frame(problem, snapshot, all).extent_points(),
                              static_cast<double>(options.width) / options.height);
}

void write_picture(const Problem& problem, const Snapshot& snapshot, const PictureOptions& options,
                   const std::string& png) {
  const auto context = make_offscreen_context(options.width, options.height);
  Renderer renderer;
  const OrbitCamera camera = picture_camera(problem, snapshot, options);
  write_png(png, renderer.render_image(make_render_frame(problem, snapshot, options.frame), camera,
                                       options.width, options.height));
}

void write_frames(const Problem& problem, const Snapshot& snapshot, const PictureOptions& options,
                  int count, const std::string& dir) {
  const auto context = make_offscreen_context(options.width, options.height);
  Renderer renderer;
  write_frames(renderer, problem, snapshot, picture_camera(problem, snapshot, options),
               options.width, options.height, options.frame, count, dir);
}

void write_frames(Renderer& renderer, const Problem& problem, const Snapshot& snapshot,
                  const OrbitCamera& camera, int width, int height, const FrameOptions& options,
                  int count, const std::string& dir) {
  const double duration =
      options.clock ? options.clock->duration() : problem.dt * (snapshot.X_W.rows() - 1);
  for (int k = 0; k < count; ++k) {
    FrameOptions frame = options;
    frame.time = count == 1 ? duration : duration * k / (count - 1);
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%04d.png", k);
    write_png(dir + name, renderer.render_image(make_render_frame(problem, snapshot, frame), camera,
                                                width, height));
  }
}

}  // namespace isoemp
