#include <glad/gl.h>

#include "render/renderer.h"

#include <cmath>
#include <map>
#include <sstream>

#include "common/error.h"
#include "geometry/mesh_file.h"
#include "geometry/triangle_mesh.h"
#include "kinematics/forward_kinematics.h"
#include "render/shader_sources.h"

namespace isoemp {
namespace {

GLuint compile(GLenum type, const std::string& name) {
  const std::string* source = render::shader_source(name);
  if (!source) throw Error("shader '" + name + "' is not embedded in this build");
  const GLuint shader = glCreateShader(type);
  const char* text = source->c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw Error("shader " + name + " does not compile: " + log);
  }
  return shader;
}

GLuint link(std::initializer_list<std::pair<GLenum, const char*>> stages) {
  const GLuint program = glCreateProgram();
  std::vector<GLuint> shaders;
  for (const auto& [type, name] : stages) {
    shaders.push_back(compile(type, name));
    glAttachShader(program, shaders.back());
  }
  glLinkProgram(program);
  for (GLuint s : shaders) glDeleteShader(s);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    throw Error(std::string("shader program does not link: ") + log);
  }
  return program;
}

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
  bool has_colors = false;  // per-vertex colours of the file's own materials
};

GpuMesh upload(const TriangleMesh& mesh) {
  GpuMesh g;
  g.has_colors = !mesh.colors.empty();
  const int stride = g.has_colors ? 10 : 6;
  std::vector<float> data;
  data.reserve(mesh.positions.size() * stride);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    data.insert(data.end(), {mesh.positions[i].x(), mesh.positions[i].y(), mesh.positions[i].z(),
                             mesh.normals[i].x(), mesh.normals[i].y(), mesh.normals[i].z()});
    if (g.has_colors) data.insert(data.end(), mesh.colors[i].data(), mesh.colors[i].data() + 4);
  }
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, data.size() * sizeof(float), data.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &g.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.size() * sizeof(std::uint32_t),
               mesh.indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  if (g.has_colors) {
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride * sizeof(float),
                          reinterpret_cast<void*>(6 * sizeof(float)));
  }
  glBindVertexArray(0);
  g.count = static_cast<GLsizei>(mesh.indices.size());
  return g;
}

std::string key_of(const LinkShape& s) {
  std::ostringstream k;
  k.precision(9);
  k << static_cast<int>(s.type) << ':' << s.size.transpose() << ':' << s.radius << ':' << s.length
    << ':' << s.mesh << ':' << s.scale.transpose();
  return k.str();
}

TriangleMesh shape_mesh(const LinkShape& s) {
  switch (s.type) {
    case LinkShape::Type::kBox:
      return make_box(s.size);
    case LinkShape::Type::kCylinder:
      return make_cylinder(s.radius, s.length);
    case LinkShape::Type::kSphere:
      return make_sphere(s.radius);
    case LinkShape::Type::kMesh:
      return load_mesh_file(s.mesh, s.scale);
  }
  return {};
}

LinkShape obstacle_shape(const Obstacle& o) {
  LinkShape s;
  switch (o.type) {
    case Obstacle::Type::kSphere:
      s.type = LinkShape::Type::kSphere;
      s.radius = o.radius;
      break;
    case Obstacle::Type::kBox:
      s.type = LinkShape::Type::kBox;
      s.size = o.size;
      break;
    case Obstacle::Type::kCapsule:  // a capsule as a mesh key of its own
      s.type = LinkShape::Type::kMesh;
      s.mesh = "capsule";
      s.radius = o.radius;
      s.length = o.length;
      break;
    case Obstacle::Type::kMesh:
      s.type = LinkShape::Type::kMesh;
      s.mesh = o.mesh;
      s.scale = o.scale;
      break;
    case Obstacle::Type::kPlane:  // a thin 3 m square slab just below the surface
      s.type = LinkShape::Type::kBox;
      s.size = Eigen::Vector3d(3.0, 3.0, 0.004);
      break;
  }
  return s;
}

}  // namespace

struct Renderer::Impl {
  GLuint mesh_program = 0, line_program = 0;
  std::map<std::string, GpuMesh> meshes;
  GLuint line_vao = 0, line_vbo = 0;
  Eigen::Matrix4f view_projection;
  Eigen::Vector3f eye;
  int width = 0, height = 0;
  // An offscreen colour + depth target, remade when the size or sample count changes.
  struct Target {
    GLuint fbo = 0, color = 0, depth = 0;
    int width = 0, height = 0, samples = -1;
    bool fit(int w, int h, int s) {
      if (w == width && h == height && s == samples) return true;
      if (fbo == 0) {
        glGenFramebuffers(1, &fbo);
        glGenRenderbuffers(1, &color);
        glGenRenderbuffers(1, &depth);
      }
      glBindRenderbuffer(GL_RENDERBUFFER, color);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA8, w, h);
      glBindRenderbuffer(GL_RENDERBUFFER, depth);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_DEPTH_COMPONENT24, w, h);
      glBindFramebuffer(GL_FRAMEBUFFER, fbo);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
      width = w;
      height = h;
      samples = s;
      return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    }
    void release() {
      if (fbo == 0) return;
      glDeleteFramebuffers(1, &fbo);
      glDeleteRenderbuffers(1, &color);
      glDeleteRenderbuffers(1, &depth);
    }
  };
  Target multisample, resolved;
  int samples = 4;
  bool has_picture = false;
  GLint window_depth_bits = -1;  // -1: not asked yet

  const GpuMesh& mesh(const LinkShape& s) {
    const std::string key = key_of(s);
    auto it = meshes.find(key);
    if (it != meshes.end()) return it->second;
    const TriangleMesh m = s.mesh == "capsule" ? make_capsule(s.radius, s.length) : shape_mesh(s);
    return meshes.emplace(key, upload(m)).first->second;
  }

  // With `mesh_colors`, a mesh that has colours of its own draws them (alpha times color's).
  void draw_mesh(const GpuMesh& m, const Eigen::Isometry3d& pose, const Eigen::Vector4f& color,
                 bool mesh_colors = false) {
    const Eigen::Matrix4f model = pose.matrix().cast<float>();
    const Eigen::Matrix3f normal_matrix = model.topLeftCorner<3, 3>().inverse().transpose();
    glUniformMatrix4fv(glGetUniformLocation(mesh_program, "model"), 1, GL_FALSE, model.data());
    glUniformMatrix3fv(glGetUniformLocation(mesh_program, "normal_matrix"), 1, GL_FALSE,
                       normal_matrix.data());
    glUniform4fv(glGetUniformLocation(mesh_program, "color"), 1, color.data());
    glUniform1i(glGetUniformLocation(mesh_program, "use_vertex_color"),
                mesh_colors && m.has_colors ? 1 : 0);
    glBindVertexArray(m.vao);
    glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
  }

  void draw_lines(const std::vector<float>& vertices, float width_px) {
    if (vertices.empty()) return;
    glUseProgram(line_program);
    glUniformMatrix4fv(glGetUniformLocation(line_program, "view_projection"), 1, GL_FALSE,
                       view_projection.data());
    glUniform2f(glGetUniformLocation(line_program, "viewport"), static_cast<float>(width),
                static_cast<float>(height));
    glUniform1f(glGetUniformLocation(line_program, "width"), width_px);
    glBindVertexArray(line_vao);
    glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
    glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(float), vertices.data(), GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(vertices.size() / 14));
  }

  static void add_segment(std::vector<float>& v, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector4f& ca, const Eigen::Vector4f& cb) {
    v.insert(v.end(), {float(a.x()), float(a.y()), float(a.z()), ca[0], ca[1], ca[2], ca[3]});
    v.insert(v.end(), {float(b.x()), float(b.y()), float(b.z()), cb[0], cb[1], cb[2], cb[3]});
  }

  void draw_robot(const RenderFrame& frame, const RenderFrame::RobotPose& pose) {
    KinematicsWorkspace ws(*frame.robot);
    forward_kinematics(*frame.robot, pose.q, ws);
    const auto& links = frame.robot->links();
    for (size_t i = 0; i < links.size(); ++i) {
      const bool hit = i < pose.highlighted_links.size() && pose.highlighted_links[i];
      const Eigen::Isometry3d T = link_pose(ws, links[i]);
      for (const LinkShape& s : links[i].visuals) {
        // The URDF's material, else the mesh's own colours, else the neutral grey of rgba.
        Eigen::Vector4f color = s.rgba.cast<float>();
        if (hit) color = Eigen::Vector4f(0.9f, 0.1f, 0.1f, 1.0f);
        color[3] *= pose.alpha;
        draw_mesh(mesh(s), T * s.origin, color, !hit && !s.has_material);
      }
    }
  }

  // Draws into the bound framebuffer's w x h rectangle at (x, y), clearing only that.
  void draw(const RenderFrame& frame, const OrbitCamera& camera, int w, int h, int x = 0,
            int y = 0) {
    width = w;
    height = h;
    glViewport(x, y, w, h);
    glScissor(x, y, w, h);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0.94f, 0.94f, 0.95f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    view_projection = camera.projection(static_cast<double>(w) / h) * camera.view();
    eye = camera.eye().cast<float>();

    // Ground grid on z = 0 under everything drawn: 0.1 m cells, a darker line every 0.5 m.
    if (frame.grid) {
      const Eigen::AlignedBox3d box = frame.bounds();
      const double reach = std::max(box.max().head<2>().cwiseAbs().maxCoeff(),
                                    box.min().head<2>().cwiseAbs().maxCoeff());
      const double extent = std::ceil((reach + 0.3) * 2.0) / 2.0;  // to the next 0.5 m
      std::vector<float> minor, major;
      const int n = static_cast<int>(std::lround(extent / 0.1));
      for (int i = -n; i <= n; ++i) {
        auto& v = (i % 5 == 0) ? major : minor;
        const Eigen::Vector4f c = (i % 5 == 0) ? Eigen::Vector4f(0.62f, 0.63f, 0.66f, 1.f)
                                               : Eigen::Vector4f(0.80f, 0.81f, 0.83f, 1.f);
        add_segment(v, {i * 0.1, -extent, 0}, {i * 0.1, extent, 0}, c, c);
        add_segment(v, {-extent, i * 0.1, 0}, {extent, i * 0.1, 0}, c, c);
      }
      glDepthMask(GL_FALSE);  // the grid never hides what lies on it
      draw_lines(minor, 1.0f);
      draw_lines(major, 1.5f);
      glDepthMask(GL_TRUE);
    }

    glUseProgram(mesh_program);
    glUniformMatrix4fv(glGetUniformLocation(mesh_program, "view_projection"), 1, GL_FALSE,
                       view_projection.data());
    glUniform3fv(glGetUniformLocation(mesh_program, "eye"), 1, eye.data());
    if (frame.robot && !frame.poses.empty()) draw_robot(frame, frame.poses.front());
    for (const RenderFrame::Marker& m : frame.markers) {
      LinkShape sphere;
      sphere.type = LinkShape::Type::kSphere;
      sphere.radius = m.radius;
      draw_mesh(mesh(sphere), Eigen::Isometry3d(Eigen::Translation3d(m.position)), m.color);
      if (m.arrow && m.arrow->norm() > 1e-9) {
        LinkShape cone;
        cone.type = LinkShape::Type::kMesh;
        cone.mesh = "cone";
        const double length = m.arrow->norm();
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() =
            Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), *m.arrow / length)
                .toRotationMatrix();
        pose.translation() = m.position + *m.arrow;
        auto it = meshes.find("cone");
        if (it == meshes.end()) it = meshes.emplace("cone", upload(make_cone(0.012, 0.035))).first;
        draw_mesh(it->second, pose, m.color);
      }
    }

    for (const RenderFrame::Polyline& line : frame.lines) {
      std::vector<float> v;
      for (size_t i = 1; i < line.points.size(); ++i) {
        const Eigen::Vector4f& ca =
            line.colors.size() > 1 ? line.colors[i - 1] : line.colors.front();
        const Eigen::Vector4f& cb = line.colors.size() > 1 ? line.colors[i] : line.colors.front();
        add_segment(v, line.points[i - 1], line.points[i], ca, cb);
      }
      draw_lines(v, line.width_px);
    }
    std::vector<float> axes;
    for (const RenderFrame::Axes& a : frame.axes) {
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector4f c(0.15f, 0.15f, 0.15f, 1.f);
        c[k] = 0.85f;
        add_segment(axes, a.pose.translation(), a.pose * (a.length * Eigen::Vector3d::Unit(k)), c,
                    c);
      }
    }
    for (const RenderFrame::Marker& m : frame.markers) {
      if (m.arrow) add_segment(axes, m.position, m.position + *m.arrow, m.color, m.color);
    }
    draw_lines(axes, 3.0f);

    // Translucent last, without writing depth: ghosts, then obstacles.
    glDepthMask(GL_FALSE);
    glUseProgram(mesh_program);
    for (size_t i = 1; i < frame.poses.size(); ++i) {
      if (frame.robot) draw_robot(frame, frame.poses[i]);
    }
    for (const Obstacle& o : frame.obstacles) {
      Eigen::Isometry3d pose = o.pose;
      if (o.type == Obstacle::Type::kPlane) {
        pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), o.normal)
                            .toRotationMatrix();
        pose.translation() = (o.offset - 0.002) * o.normal;
      }
      draw_mesh(mesh(obstacle_shape(o)), pose, Eigen::Vector4f(0.75f, 0.35f, 0.30f, 0.35f));
    }
    glDepthMask(GL_TRUE);
    glBindVertexArray(0);
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {
  impl_->mesh_program = link({{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, "mesh.frag"}});
  impl_->line_program = link({{GL_VERTEX_SHADER, "line.vert"}, {GL_FRAGMENT_SHADER, "line.frag"}});
  glGenVertexArrays(1, &impl_->line_vao);
  glBindVertexArray(impl_->line_vao);
  glGenBuffers(1, &impl_->line_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, impl_->line_vbo);
  // One instance per segment: its two vertices (position, colour) side by side.
  const GLsizei segment = 14 * sizeof(float);
  for (GLuint end = 0; end < 2; ++end) {
    const size_t offset = end * 7 * sizeof(float);
    glEnableVertexAttribArray(2 * end);
    glVertexAttribPointer(2 * end, 3, GL_FLOAT, GL_FALSE, segment, reinterpret_cast<void*>(offset));
    glVertexAttribDivisor(2 * end, 1);
    glEnableVertexAttribArray(2 * end + 1);
    glVertexAttribPointer(2 * end + 1, 4, GL_FLOAT, GL_FALSE, segment,
                          reinterpret_cast<void*>(offset + 3 * sizeof(float)));
    glVertexAttribDivisor(2 * end + 1, 1);
  }
  glBindVertexArray(0);
}

Renderer::~Renderer() {
  for (auto& [key, m] : impl_->meshes) {
    glDeleteVertexArrays(1, &m.vao);
    glDeleteBuffers(1, &m.vbo);
    glDeleteBuffers(1, &m.ebo);
  }
  glDeleteVertexArrays(1, &impl_->line_vao);
  glDeleteBuffers(1, &impl_->line_vbo);
  glDeleteProgram(impl_->mesh_program);
  glDeleteProgram(impl_->line_program);
}

void Renderer::set_samples(int samples) { impl_->samples = std::clamp(samples, 0, 16); }

bool Renderer::has_depth(int framebuffer) {
  GLint bits = 0;
  if (framebuffer == 0) {  // a window's: asked once, its attachments do not change
    if (impl_->window_depth_bits < 0) {
      glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_DEPTH,
                                            GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE,
                                            &impl_->window_depth_bits);
    }
    return impl_->window_depth_bits > 0;
  }
  GLint type = GL_NONE;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
  if (type != GL_NONE) {
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
  }
  return bits > 0;
}

void Renderer::draw(const RenderFrame& frame, const OrbitCamera& camera, int width, int height,
                    int x, int y) {
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int samples = std::min<GLint>(impl_->samples, max_samples);
  // One sample per pixel (a moving view) goes straight into the bound framebuffer when it has
  // a depth buffer: on llvmpipe a picture drawn elsewhere must be rasterized on its own before
  // it can be copied, which took 1-2.5 ms of a 15-18 ms editor frame at 1280 x 800.
  if (samples <= 1 && has_depth(target)) {
    impl_->draw(frame, camera, width, height, x, y);
    impl_->has_picture = false;
    return;
  }
  // Otherwise drawn into the renderer's own buffers (multisampled, then resolved), kept for
  // redraw(), and copied into whatever framebuffer was bound (a window's, or render_image's).
  Impl::Target& resolved = impl_->resolved;
  if (!resolved.fit(width, height, 0)) {
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    throw Error("OpenGL: cannot make a framebuffer for the view");
  }
  if (samples > 1) {
    Impl::Target& ms = impl_->multisample;
    if (!ms.fit(width, height, samples)) {
      glBindFramebuffer(GL_FRAMEBUFFER, target);
      throw Error("OpenGL: cannot make a multisampled framebuffer");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, ms.fbo);
    impl_->draw(frame, camera, width, height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved.fbo);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  } else {
    glBindFramebuffer(GL_FRAMEBUFFER, resolved.fbo);
    impl_->draw(frame, camera, width, height);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  impl_->has_picture = true;
  redraw(x, y);
}

bool Renderer::redraw(int x, int y) {
  if (!impl_->has_picture) return false;
  const Impl::Target& resolved = impl_->resolved;
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved.fbo);
  glBlitFramebuffer(0, 0, resolved.width, resolved.height, x, y, x + resolved.width,
                    y + resolved.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  return true;
}

Image Renderer::render_image(const RenderFrame& frame, const OrbitCamera& camera, int width,
                             int height, int samples) {
  GLuint fbo = 0, color = 0;
  glGenFramebuffers(1, &fbo);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  const int view_samples = impl_->samples;
  impl_->samples = std::clamp(samples, 0, 16);
  draw(frame, camera, width, height);  // no depth here: always through the renderer's buffers
  impl_->samples = view_samples;
  impl_->has_picture = false;  // the view's picture is no longer in the buffers
  Image image = read_framebuffer(0, 0, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(1, &color);
  return image;
}

void begin_window_frame(int width, int height, const Eigen::Vector3f& rgb) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  glClearColor(rgb.x(), rgb.y(), rgb.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

Image read_window(int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return read_framebuffer(0, 0, width, height);
}

Image read_framebuffer(int x, int y, int width, int height) {
  Image image{width, height, std::vector<std::uint8_t>(static_cast<size_t>(width) * height * 4)};
  std::vector<std::uint8_t> rows(image.rgba.size());
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const size_t stride = static_cast<size_t>(width) * 4;
  for (int r = 0; r < height; ++r) {  // GL rows come bottom-up
    std::copy_n(rows.data() + (height - 1 - r) * stride, stride, image.rgba.data() + r * stride);
  }
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;  // opaque picture
  return image;
}

}  // namespace isoemp
