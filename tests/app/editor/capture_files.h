#pragma once

#include <string>

namespace isoemp::test {

// Captures the editor tests drop, written to the test temp folder: a lab C3D's layout (38
// markers, two of them LWristTop and RWristTop, 120 frames at 100 Hz along an arc in mm) and a
// BVH with one joint below the root (RightHand, 30 frames).
std::string wrist_markers_c3d();
std::string right_hand_bvh();
// The marker picker's session as an editor script written to temp_path(name): drop
// wrist_markers_c3d(), filter "WristTop", tick both, "Use (mean of 2)", expect the markers and
// the status, then undo the pick from the Edit menu by its name.
std::string wrist_pick_script(const std::string& name);

}  // namespace isoemp::test
