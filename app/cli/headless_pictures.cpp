#include "headless_pictures.h"

#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "number_list.h"
#include "render/gl_context.h"
#include "render/renderer.h"

namespace isoemp::cli {
namespace {

constexpr double kDegree = M_PI / 180.0;

OrbitCamera camera_for(const Problem& problem, const Snapshot& snapshot,
                       const PictureOptions& options) {
  if (options.camera) return *options.camera;
  FrameOptions all = options.frame;
  all.ghosts = 6;  // frame the robot over the whole motion, not one pose
  return OrbitCamera::framing(make_render_frame(problem, snapshot, all).bounds(),
                              static_cast<double>(options.width) / options.height);
}

}  // namespace

void parse_size(const std::string& text, PictureOptions& options) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w <= 0 ||
      h <= 0 || w > 16384 || h > 16384) {
    throw Error("--size: expected WIDTHxHEIGHT in pixels (e.g. 1280x960), got '" + text + "'");
  }
  options.width = w;
  options.height = h;
}

OrbitCamera parse_camera(const std::string& text) {
  const std::vector<double> v = parse_number_list(text, "--camera");
  if (v.size() != 3 && v.size() != 6) {
    throw Error("--camera: expected azimuth,elevation,distance[,tx,ty,tz] (degrees, metres)");
  }
  if (!(v[2] > 0)) throw Error("--camera: the distance must be > 0");
  OrbitCamera camera;
  camera.azimuth = v[0] * kDegree;
  camera.elevation = v[1] * kDegree;
  camera.distance = v[2];
  if (v.size() == 6) camera.target = Eigen::Vector3d(v[3], v[4], v[5]);
  return camera;
}

void write_picture(const Problem& problem, const Snapshot& snapshot, const PictureOptions& options,
                   const std::string& png) {
  const auto context = make_offscreen_context(options.width, options.height);
  Renderer renderer;
  const OrbitCamera camera = camera_for(problem, snapshot, options);
  write_png(png, renderer.render_image(make_render_frame(problem, snapshot, options.frame), camera,
                                       options.width, options.height));
}

void write_frames(const Problem& problem, const Snapshot& snapshot, const PictureOptions& options,
                  int count, const std::string& dir) {
  const auto context = make_offscreen_context(options.width, options.height);
  Renderer renderer;
  const OrbitCamera camera = camera_for(problem, snapshot, options);
  const double duration = problem.dt * (snapshot.X_W.rows() - 1);
  for (int k = 0; k < count; ++k) {
    FrameOptions frame = options.frame;
    frame.time = count == 1 ? duration : duration * k / (count - 1);
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%04d.png", k);
    write_png(dir + name, renderer.render_image(make_render_frame(problem, snapshot, frame), camera,
                                                options.width, options.height));
  }
}

}  // namespace isoemp::cli
