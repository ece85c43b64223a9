#pragma once

#include <optional>

#include <Eigen/Core>

#include "render/orbit_camera.h"
#include "render/render_frame.h"
#include "selection.h"
#include "view_ray.h"

namespace isoemp::editor {

class EditorDocument;
struct SessionView;
struct DynamicsPlayback;

// The 3D view's rectangle in window pixels, from the top left.
struct ViewRect {
  float x = 0, y = 0, width = 1, height = 1;
};

// The 3D view: its camera, mouse gestures (orbit: left drag; pan: right or middle drag, or
// shift + left; zoom: wheel), picking by click, and the move handles of the selection (drag
// an axis arrow to move along it, the centre square to move on the horizontal plane); a
// selected obstacle also has orange resize grips (radius, box sizes, capsule ends).
class SceneView {
 public:
  // Call inside the ImGui frame: reads the mouse over `rect` and draws the handles.
  void interact(EditorDocument& document, const ViewRect& rect);
  // What the view shows: the search's latest state, with the document's obstacles and
  // via-points as edited (they lead the search by an update), and the selection marked.
  // `simulated`: show the Bullet replay's robot and executed path instead of the search's.
  RenderFrame frame(const EditorDocument& document, const SessionView& view, double time,
                    const DynamicsPlayback* simulated = nullptr) const;
  // Frames everything in `rect` (the F key, and the first picture of a scene).
  void frame_all(const EditorDocument& document, const SessionView& view, const ViewRect& rect);

  OrbitCamera camera;
  bool framed = false;  // frame_all has run for the current scene

 private:
  enum class Handle { kNone, kX, kY, kZ, kPlane, kResize };
  Handle hovered_handle(const Eigen::Vector3d& centre, const ViewRect& rect,
                        const Eigen::Vector2d& mouse, double length) const;
  double handle_length(const Eigen::Vector3d& centre, const ViewRect& rect) const;

  Handle dragging_ = Handle::kNone;
  Selection dragged_;
  Eigen::Vector3d drag_start_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d drag_start_hit_ = Eigen::Vector3d::Zero();
  double drag_start_s_ = 0.0;
  int resize_ = -1;  // the ResizeHandle::Kind hovered or dragged, with Handle::kResize
  bool orbiting_ = false, panning_ = false;
};

}  // namespace isoemp::editor
