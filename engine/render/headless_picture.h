#pragma once

#include <optional>
#include <string>

#include "optim/problem.h"
#include "optim/snapshot.h"
#include "render/orbit_camera.h"
#include "render/render_frame.h"

namespace isoemp {

// A picture's size [px], camera and what the frame shows.
struct PictureOptions {
  int width = 1280;
  int height = 960;
  std::optional<OrbitCamera> camera;  // default: one that frames the whole motion
  FrameOptions frame;
};

// The camera of a picture: options.camera, else the default one, which fits the robot over
// the whole motion, the paths, obstacles and via-points tightly (not the grid).
OrbitCamera picture_camera(const Problem& problem, const Snapshot& snapshot,
                           const PictureOptions& options);

// Headless pictures through OSMesa (no display needed): one PNG of the snapshot, or `count`
// frames of the robot executing it (frame_0000.png ...) in `dir` with a fixed camera.
void write_picture(const Problem& problem, const Snapshot& snapshot, const PictureOptions& options,
                   const std::string& png);
// `count` frames of the robot executing the snapshot into `dir`, one fixed camera.
void write_frames(const Problem& problem, const Snapshot& snapshot, const PictureOptions& options,
                  int count, const std::string& dir);

class Renderer;
// The frames with a renderer of the current context (the editor's window) and a given camera.
void write_frames(Renderer& renderer, const Problem& problem, const Snapshot& snapshot,
                  const OrbitCamera& camera, int width, int height, const FrameOptions& options,
                  int count, const std::string& dir);

}  // namespace isoemp
