#pragma once

#include <string>

namespace isoemp::test {

// Captures the editor tests drop, written to the test temp folder: a lab C3D's layout (38
// markers, two of them LWristTop and RWristTop, 120 frames at 100 Hz along an arc in mm) and a
// BVH with one joint below the root (RightHand; the root moves along x and z, the hand turns
// `turn` degrees a frame about z).
std::string wrist_markers_c3d();
std::string right_hand_bvh(int frames = 30, double frame_time = 0.02, double turn = 0.0);
// The marker picker's session as an editor script written to temp_path(name): drop
// wrist_markers_c3d(), filter "WristTop", tick both, "Use (mean of 2)", expect the markers and
// the status, then undo the pick from the Edit menu by its name.
std::string wrist_pick_script(const std::string& name);

}  // namespace isoemp::test
