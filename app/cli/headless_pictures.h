#pragma once

#include <string>

#include "render/headless_picture.h"
#include "render/orbit_camera.h"

namespace isoemp::cli {

// "1280x960" -> width, height; "az,el,dist[,tx,ty,tz]" (degrees, metres) -> a camera. Throw
// Error naming the option.
// The largest picture: 4096 x 4096 (with 4x multisampling about 600 MB); each side at most
// 16384.
constexpr long long kMaxPicturePixels = 4096LL * 4096;
void parse_size(const std::string& text, PictureOptions& options);
OrbitCamera parse_camera(const std::string& text);

// write_picture and write_frames live in render/headless_picture.h (isoemp::).

}  // namespace isoemp::cli
