#include "capture_files.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/demonstration/c3d_writer.h"
#include "support/test_paths.h"

namespace isoemp::test {

std::string wrist_markers_c3d() {
  const std::string path = temp_path("wrist_markers_38.c3d");
  if (std::filesystem::exists(path)) return path;
  C3dSpec spec;
  spec.labels = {"LWristTop", "RWristTop", "LWristBot", "RWristBot"};
  for (int i = static_cast<int>(spec.labels.size()); i < 38; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "M%02d", i + 1);
    spec.labels.push_back(name);
  }
  for (int f = 0; f < 120; ++f) {
    const double a = 0.02 * f;
    std::vector<Eigen::Vector3d> frame;
    for (int m = 0; m < 38; ++m)
      frame.emplace_back(100.0 * std::cos(a) + 5.0 * m, 100.0 * std::sin(a) + (m % 2) * 20.0,
                         1000.0 + 2.0 * m);
    spec.points.push_back(frame);
  }
  write_c3d(path, spec);
  return path;
}

std::string right_hand_bvh(int frames, double frame_time, double turn) {
  std::string text = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT RightHand
  {
    OFFSET 20 0 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 5 0 0
    }
  }
}
MOTION
)";
  text +=
      "Frames: " + std::to_string(frames) + "\nFrame Time: " + std::to_string(frame_time) + "\n";
  for (int f = 0; f < frames; ++f)
    text += std::to_string(0.5 * f) + " 0 " + std::to_string(0.2 * f) + " 0 0 0 " +
            std::to_string(turn * f) + " 0 0\n";
  return write_temp_file("right_hand.bvh", text);
}

std::string wrist_pick_script(const std::string& name) {
  return write_temp_file(name, "drop " + wrist_markers_c3d() +
                                   "\n"
                                   "expect-status \"choose a marker\"\n"
                                   "click filter\n"
                                   "type WristTop\n"
                                   "click LWristTop\n"
                                   "click RWristTop\n"
                                   "click \"Use (mean of 2)\"\n"
                                   "expect demonstration.markers [\"LWristTop\", \"RWristTop\"]\n"
                                   "expect-status \"following the mean of LWristTop, RWristTop\"\n"
                                   "click \"Edit/Undo pick markers LWristTop, RWristTop\"\n"
                                   "expect-status \"choose a marker\"\n");
}

}  // namespace isoemp::test
