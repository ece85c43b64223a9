#include "scene_view.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "camera_control.h"
#include "cost/via_point_outcome.h"
#include "dynamics_playback.h"
#include "editor_document.h"
#include "optimization_session.h"
#include "policy/location_transform.h"
#include "resize_handles.h"

namespace isoemp::editor {
namespace {

constexpr float kHandlePixels = 80.0f;
const Eigen::Vector4f kSelected(1.0f, 0.78f, 0.05f, 1.0f);

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-9), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

Eigen::Vector3d axis_of(int i) { return Eigen::Vector3d::Unit(i); }

// The camera's right in W: where radius grips sit, facing the user.
Eigen::Vector3d camera_side(const OrbitCamera& camera) {
  const Eigen::Vector3d forward = (camera.target - camera.eye()).normalized();
  Eigen::Vector3d side = forward.cross(Eigen::Vector3d::UnitZ());
  return side.norm() > 1e-6 ? side.normalized() : Eigen::Vector3d::UnitX();
}

// The 12 edges of a box as one polyline (some edges twice).
RenderFrame::Polyline box_outline(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half) {
  static const int path[] = {0, 1, 3, 2, 0, 4, 5, 7, 6, 4, 5, 1, 3, 7, 6, 2};
  RenderFrame::Polyline line{{}, {kSelected}, 2.0f};
  for (int i : path) {
    const Eigen::Vector3d corner((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                 (i & 4) ? half.z() : -half.z());
    line.points.push_back(pose * corner);
  }
  return line;
}

Eigen::Vector3d half_extent(const Obstacle& o) {
  switch (o.type) {
    case Obstacle::Type::kBox:
      return 0.5 * o.size;
    case Obstacle::Type::kCapsule:
      return Eigen::Vector3d(o.radius, o.radius, o.radius + 0.5 * o.length);
    case Obstacle::Type::kMesh:
      return 0.5 * o.scale;  // a hint only: meshes have their own extent
    default:
      return Eigen::Vector3d::Constant(o.radius);
  }
}

}  // namespace

double SceneView::handle_length(const Eigen::Vector3d& centre, const ViewRect& rect) const {
  const double depth = std::max((centre - camera.eye()).norm(), 1e-3);
  return kHandlePixels * 2.0 * depth * std::tan(0.5 * camera.fov_y) / rect.height;
}

SceneView::Handle SceneView::hovered_handle(const Eigen::Vector3d& centre, const ViewRect& rect,
                                            const Eigen::Vector2d& mouse, double length) const {
  const auto c = project(camera, centre, rect.width, rect.height);
  if (!c) return Handle::kNone;
  if ((*c - mouse).cwiseAbs().maxCoeff() < 8.0) return Handle::kPlane;
  for (int i = 0; i < 3; ++i) {
    const auto end = project(camera, centre + length * axis_of(i), rect.width, rect.height);
    if (end && segment_distance(mouse, *c, *end) < 6.0) return static_cast<Handle>(i + 1);
  }
  return Handle::kNone;
}

void SceneView::interact(EditorDocument& document, const ViewRect& rect) {
  ImGuiIO& io = ImGui::GetIO();
  const Eigen::Vector2d mouse(io.MousePos.x - rect.x, io.MousePos.y - rect.y);
  const bool inside = mouse.x() >= 0 && mouse.y() >= 0 && mouse.x() < rect.width &&
                      mouse.y() < rect.height && !io.WantCaptureMouse;
  const Scene& scene = document.scene();
  const std::optional<Eigen::Vector3d> centre = selection_position(scene, document.selection);
  const double length = centre ? handle_length(*centre, rect) : 0.0;
  Handle hover = centre && inside && dragging_ == Handle::kNone
                     ? hovered_handle(*centre, rect, mouse, length)
                     : Handle::kNone;
  const Ray ray = pixel_ray(camera, mouse.x(), mouse.y(), rect.width, rect.height);
  // The selected obstacle's resize grips, before the move handles they may sit on.
  const Obstacle* selected_obstacle =
      document.selection.kind == Selection::Kind::kObstacle && document.selection.index >= 0 &&
              document.selection.index < static_cast<int>(scene.obstacles.size())
          ? &scene.obstacles[document.selection.index]
          : nullptr;
  const Eigen::Vector3d side = camera_side(camera);
  const std::vector<ResizeHandle> grips =
      selected_obstacle ? resize_handles(*selected_obstacle, side) : std::vector<ResizeHandle>{};
  int hover_grip = -1;
  if (inside && dragging_ == Handle::kNone) {
    double best = 8.0;
    for (const ResizeHandle& g : grips) {
      const auto px = project(camera, g.position, rect.width, rect.height);
      if (px && (*px - mouse).norm() < best) {
        best = (*px - mouse).norm();
        hover_grip = static_cast<int>(g.kind);
      }
    }
    if (hover_grip >= 0) hover = Handle::kResize;
  }

  // Start a gesture.
  if (inside && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.KeyShift) {
    if (hover != Handle::kNone) {
      dragging_ = hover;
      dragged_ = document.selection;
      drag_start_position_ = *centre;
      resize_ = hover_grip;
      if (hover == Handle::kResize) {
        // nothing to remember: the grip follows the mouse along its axis
      } else if (hover == Handle::kPlane) {
        const auto hit = intersect_plane(ray, *centre, Eigen::Vector3d::UnitZ());
        drag_start_hit_ = hit ? *hit : *centre;
      } else {
        drag_start_s_ =
            closest_on_axis(ray, *centre, axis_of(static_cast<int>(hover) - 1)).value_or(0.0);
      }
    } else {
      // Pick the nearest frame, obstacle or via-point centre within 14 pixels.
      Selection best;
      double best_distance = 14.0;
      const auto consider = [&](const Selection& s) {
        const auto p = selection_position(scene, s);
        if (!p) return;
        const auto px = project(camera, *p, rect.width, rect.height);
        if (px && (*px - mouse).norm() < best_distance) {
          best_distance = (*px - mouse).norm();
          best = s;
        }
      };
      consider({Selection::Kind::kFrameD, -1});
      for (int i = 0; i < static_cast<int>(scene.obstacles.size()); ++i)
        consider({Selection::Kind::kObstacle, i});
      for (int i = 0; i < static_cast<int>(scene.via_points.size()); ++i)
        consider({Selection::Kind::kViaPoint, i});
      if (best.kind != Selection::Kind::kNone) {
        document.selection = best;
      } else {
        orbiting_ = true;  // a click on nothing keeps the selection and turns the view
      }
    }
  }
  if (inside && (ImGui::IsMouseClicked(ImGuiMouseButton_Right) ||
                 ImGui::IsMouseClicked(ImGuiMouseButton_Middle) ||
                 (io.KeyShift && ImGui::IsMouseClicked(ImGuiMouseButton_Left))))
    panning_ = true;
  if (inside && io.MouseWheel != 0.0f) zoom(camera, io.MouseWheel);

  // Continue it.
  if (dragging_ == Handle::kResize) {
    for (const ResizeHandle& g : grips) {
      if (static_cast<int>(g.kind) != resize_) continue;
      const auto s = closest_on_axis(ray, drag_start_position_, g.axis);
      if (!s) break;
      Scene resized = document.scene();
      Obstacle& o = resized.obstacles[dragged_.index];
      resize_obstacle(o, g.kind, *s);
      if (o.radius != selected_obstacle->radius || o.size != selected_obstacle->size ||
          o.length != selected_obstacle->length)
        document.edit(
            resized,
            "resize " + selection_name(resized, dragged_) + " (" + resize_label(g.kind) + ")",
            "drag handle");
      break;
    }
  } else if (dragging_ != Handle::kNone) {
    Eigen::Vector3d to = drag_start_position_;
    if (dragging_ == Handle::kPlane) {
      if (const auto hit = intersect_plane(ray, drag_start_position_, Eigen::Vector3d::UnitZ()))
        to = drag_start_position_ + (*hit - drag_start_hit_);
    } else {
      const Eigen::Vector3d axis = axis_of(static_cast<int>(dragging_) - 1);
      if (const auto s = closest_on_axis(ray, drag_start_position_, axis))
        to = drag_start_position_ + (*s - drag_start_s_) * axis;
    }
    Scene moved = document.scene();
    if (move_selection(moved, dragged_, to) && selection_position(document.scene(), dragged_) != to)
      document.edit(moved, "move " + selection_name(moved, dragged_), "drag handle");
  } else if (orbiting_ || panning_) {
    const ImVec2 d = io.MouseDelta;
    if (orbiting_) orbit(camera, d.x, d.y);
    if (panning_) pan(camera, d.x, d.y, static_cast<int>(rect.height));
  }
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Right) &&
      !ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
    if (dragging_ != Handle::kNone) document.end_drag();
    dragging_ = Handle::kNone;
    orbiting_ = panning_ = false;
  }

  // The handles of the selection, over the 3D picture.
  if (!centre) return;
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const auto to_screen = [&](const Eigen::Vector2d& p) {
    return ImVec2(static_cast<float>(rect.x + p.x()), static_cast<float>(rect.y + p.y()));
  };
  const auto c = project(camera, *centre, rect.width, rect.height);
  if (!c) return;
  static const ImU32 colors[] = {IM_COL32(220, 50, 50, 255), IM_COL32(40, 170, 60, 255),
                                 IM_COL32(50, 90, 230, 255)};
  const Handle active = dragging_ != Handle::kNone ? dragging_ : hover;
  for (int i = 0; i < 3; ++i) {
    const auto end = project(camera, *centre + length * axis_of(i), rect.width, rect.height);
    if (!end) continue;
    const bool lit = active == static_cast<Handle>(i + 1);
    const ImU32 color = lit ? IM_COL32(255, 200, 20, 255) : colors[i];
    draw->AddLine(to_screen(*c), to_screen(*end), color, lit ? 4.0f : 3.0f);
    const Eigen::Vector2d dir = (*end - *c).normalized();
    const Eigen::Vector2d side(-dir.y(), dir.x());
    draw->AddTriangleFilled(to_screen(*end + 10 * dir), to_screen(*end + 5 * side),
                            to_screen(*end - 5 * side), color);
  }
  const bool lit = active == Handle::kPlane;
  const ImVec2 p = to_screen(*c);
  draw->AddRectFilled(ImVec2(p.x - 6, p.y - 6), ImVec2(p.x + 6, p.y + 6),
                      lit ? IM_COL32(255, 200, 20, 255) : IM_COL32(250, 250, 250, 230));
  draw->AddRect(ImVec2(p.x - 6, p.y - 6), ImVec2(p.x + 6, p.y + 6), IM_COL32(40, 40, 40, 255));
  // Resize grips: orange diamonds (lit when hovered or dragged).
  const int active_grip = dragging_ == Handle::kResize ? resize_ : hover_grip;
  for (const ResizeHandle& g : grips) {
    const auto px = project(camera, g.position, rect.width, rect.height);
    if (!px) continue;
    const ImVec2 q = to_screen(*px);
    const bool on = static_cast<int>(g.kind) == active_grip;
    const float r = on ? 7.0f : 5.5f;
    draw->AddQuadFilled(ImVec2(q.x, q.y - r), ImVec2(q.x + r, q.y), ImVec2(q.x, q.y + r),
                        ImVec2(q.x - r, q.y),
                        on ? IM_COL32(255, 220, 40, 255) : IM_COL32(245, 140, 20, 255));
    draw->AddQuad(ImVec2(q.x, q.y - r), ImVec2(q.x + r, q.y), ImVec2(q.x, q.y + r),
                  ImVec2(q.x - r, q.y), IM_COL32(40, 40, 40, 255));
  }
}

RenderFrame SceneView::frame(const EditorDocument& document, const SessionView& view, double time,
                             const DynamicsPlayback* simulated) const {
  RenderFrame frame;
  const Snapshot* latest = view.latest();
  if (simulated && simulated->simulated) latest = simulated->simulated.get();
  if (view.problem && latest) {
    FrameOptions options;
    options.time = time;
    frame = make_render_frame(*view.problem, *latest, options);
    if (simulated && simulated->simulated) {
      RenderFrame::Polyline executed;
      executed.points = simulated->executed;
      executed.colors = {Eigen::Vector4f(0.3f, 0.95f, 0.9f, 1.0f)};
      frame.lines.push_back(executed);
    }
  } else if (view.robot) {  // the scene cannot be searched yet: the robot stands at q0
    frame.robot = view.robot;
    RenderFrame::RobotPose standing;
    standing.q = view.robot_q;
    frame.poses = {standing};
  }
  if (!document.has_scene()) return frame;
  const Scene& scene = document.scene();
  frame.obstacles = scene.obstacles;
  for (Obstacle& o : frame.obstacles) {
    if (o.type == Obstacle::Type::kMesh) o.mesh = scene.resolve(o.mesh);
  }
  // Via-points as edited; speed arrows as the search last drew them.
  std::vector<RenderFrame::Marker> markers;
  for (size_t i = 0; i < scene.via_points.size(); ++i) {
    RenderFrame::Marker m = i < frame.markers.size() ? frame.markers[i] : RenderFrame::Marker{};
    m.position = scene.via_points[i].position;
    if (!scene.via_points[i].speed) m.arrow.reset();
    markers.push_back(m);
  }
  frame.markers = markers;
  // Each via-point green where the shown roll-out's FK path passes it, red where it misses
  // (the Search panel gives the miss).
  if (view.problem && view.latest() && view.problem->cost.via_points().size() == markers.size()) {
    const Snapshot& shown = *view.latest();
    const auto outcomes = via_point_outcomes(view.problem->cost.via_points(), *view.problem->model,
                                             shown.q, view.problem->dt, {});
    for (size_t i = 0; i < outcomes.size(); ++i) {
      frame.markers[i].color = outcomes[i].met ? Eigen::Vector4f(0.3f, 0.85f, 0.3f, 1.0f)
                                               : Eigen::Vector4f(0.95f, 0.25f, 0.2f, 1.0f);
    }
  }

  const Selection& s = document.selection;
  if (s.kind == Selection::Kind::kViaPoint && s.index < static_cast<int>(frame.markers.size())) {
    frame.markers[s.index].color = kSelected;
    frame.markers[s.index].radius *= 1.4;
  } else if (s.kind == Selection::Kind::kObstacle &&
             s.index < static_cast<int>(scene.obstacles.size()) &&
             scene.obstacles[s.index].type != Obstacle::Type::kPlane) {
    const Obstacle& o = scene.obstacles[s.index];
    frame.lines.push_back(box_outline(o.pose, half_extent(o) * 1.05));
  } else if (s.kind == Selection::Kind::kFrameD) {
    LocationParameters theta_L;
    theta_L << scene.location.xyz, scene.location.rpy;
    frame.axes.push_back({location_to_transform(theta_L), 0.1});  // the initial guess
  }
  return frame;
}

void SceneView::frame_all(const EditorDocument& document, const SessionView& view,
                          const ViewRect& rect) {
  RenderFrame all = this->frame(document, view, -1.0);
  if (view.problem && view.latest()) {
    FrameOptions options;
    options.ghosts = 6;
    const RenderFrame ghosts = make_render_frame(*view.problem, *view.latest(), options);
    all.poses = ghosts.poses;
  }
  const std::vector<Eigen::Vector3d> points = all.extent_points();
  if (points.empty()) return;
  camera = OrbitCamera::fitting(points, rect.width / rect.height, camera.azimuth, camera.elevation);
  framed = true;
}

}  // namespace isoemp::editor
