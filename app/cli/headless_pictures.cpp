#include "headless_pictures.h"

#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "number_list.h"

namespace isoemp::cli {
namespace {

constexpr double kDegree = M_PI / 180.0;

}  // namespace

void parse_size(const std::string& text, PictureOptions& options) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w <= 0 ||
      h <= 0 || w > 16384 || h > 16384) {
    throw Error("--size: expected WIDTHxHEIGHT in pixels (e.g. 1280x960), got '" + text + "'");
  }
  if (static_cast<long long>(w) * h > kMaxPicturePixels) {
    throw Error("--size: " + text + " is " + std::to_string(static_cast<long long>(w) * h) +
                " pixels, above the limit of " + std::to_string(kMaxPicturePixels) +
                " (e.g. 4096x4096): the multisampled buffer would exhaust memory");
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

}  // namespace isoemp::cli
