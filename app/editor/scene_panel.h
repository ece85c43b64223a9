#pragma once

#include <string>

#include <Eigen/Core>

namespace isoemp::editor {

class EditorDocument;
struct SessionView;

// What the scene panel asks of the editor that it cannot do in its own fields.
struct SceneRequests {
  bool browse_urdf = false;
  bool browse_demonstration = false;
  bool browse_mesh = false;
  bool pick_points = false;       // open the capture's marker or joint picker
  bool place_near_robot = false;  // centre the demonstration in the reachable workspace
  bool add_via_point = false;
  double via_time = 0.0;  // where on the demonstration the via-point is picked [s]
};

// The left panel: tabs Scene (robot, demonstration, frame D, shape), Objects (obstacles and
// via-points) and Search (weights, noise, IK, optimizer). Every field is one undo step.
void draw_scene_panel(EditorDocument& document, const SessionView& view, SceneRequests& requests);

}  // namespace isoemp::editor
