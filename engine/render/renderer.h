#pragma once

#include <memory>

#include <Eigen/Core>

#include "render/orbit_camera.h"
#include "render/png_image.h"
#include "render/render_frame.h"

namespace isoemp {

// The one OpenGL 3.3 core renderer of the editor and the headless tools. Construct and use it
// with a GL context current (any GlContext); it owns the GPU meshes and shaders it makes.
class Renderer {
 public:
  // Compiles the embedded shaders; throws Error with the GLSL log if the driver refuses.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws into the currently bound framebuffer (a window's), in the width x height rectangle
  // whose bottom-left corner is at (x, y), with the set multisampling. With more than one
  // sample (or into a framebuffer without depth) the picture is drawn in the renderer's own
  // buffers and copied, and kept for redraw(); with one it is drawn in place and not kept.
  void draw(const RenderFrame& frame, const OrbitCamera& camera, int width, int height, int x = 0,
            int y = 0);
  // Copies the last picture draw() kept to (x, y) again, without drawing; false when there is
  // none. The editor redraws nothing while nothing moves.
  bool redraw(int x, int y);
  // Samples per pixel of draw(): 4 by default; 0 or 1 is much cheaper on a software renderer.
  // render_image() has its own.
  void set_samples(int samples);
  // Draws into an offscreen framebuffer with `samples` per pixel (pictures are smooth by
  // default) and reads it back.
  Image render_image(const RenderFrame& frame, const OrbitCamera& camera, int width, int height,
                     int samples = 4);

 private:
  // Whether the framebuffer (0: the window's) has a depth buffer to draw a view into.
  bool has_depth(int framebuffer);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Starts a frame of a whole window (or OSMesa buffer): its own framebuffer bound, the full
// viewport, cleared to `rgb`. Front-ends draw panels over it without touching GL themselves.
void begin_window_frame(int width, int height, const Eigen::Vector3f& rgb);
// The whole window's framebuffer as drawn so far (a screenshot of the editor).
Image read_window(int width, int height);

// The pixels of a rectangle of the bound framebuffer (GL coordinates: from the bottom left),
// as an opaque image with rows top to bottom.
Image read_framebuffer(int x, int y, int width, int height);

}  // namespace isoemp
