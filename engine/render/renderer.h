#pragma once

#include <memory>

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

  // Draws into the currently bound framebuffer of the given size (the editor's window).
  void draw(const RenderFrame& frame, const OrbitCamera& camera, int width, int height);
  // Draws with 4x multisampling into an offscreen framebuffer and reads it back.
  Image render_image(const RenderFrame& frame, const OrbitCamera& camera, int width, int height);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isoemp
