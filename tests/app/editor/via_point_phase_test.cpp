#include "via_point_phase.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/error.h"
#include "editor_document.h"
#include "scene/problem_builder.h"
#include "support/test_paths.h"

namespace isoemp::editor {
namespace {

// A 1.8 s swing-like capture (half the shipped 3 s one's samples, at the same rate).
std::string short_capture() {
  std::string csv = "t,x,y,z\n";
  for (int i = 0; i <= 216; ++i) {
    const double t = i / 120.0;
    csv += std::to_string(t) + "," + std::to_string(0.3 * std::sin(t)) + "," +
           std::to_string(0.3 * std::cos(t)) + "," + std::to_string(0.1 * t) + "\n";
  }
  return test::write_temp_file("short_capture.csv", csv);
}

TEST(ViaPointPhase, ADroppedCaptureOfAnotherDurationKeepsTheViaPointsPhaseInOneStep) {
  EditorDocument doc;
  doc.open(test::asset("scenes/golf_lwr4.json"));
  const std::optional<double> before = capture_duration(doc.scene());
  ASSERT_TRUE(before);
  EXPECT_NEAR(*before, 2.991667, 1e-6);
  const double time = doc.scene().via_points.at(0).time;  // 2.15 s of the 3 s swing

  const std::string file = short_capture();
  EXPECT_EQ(doc.import_demonstration(file, before), 1);
  const double after = *capture_duration(doc.scene());
  EXPECT_NEAR(after, 1.8, 1e-9);
  EXPECT_NEAR(doc.scene().via_points[0].time, time * after / *before, 1e-12);
  EXPECT_NO_THROW(build_problem(doc.scene()));  // the run is no longer refused
  // Undo takes back the capture and the move together.
  ASSERT_TRUE(doc.undo());
  EXPECT_DOUBLE_EQ(doc.scene().via_points[0].time, time);
  EXPECT_NE(doc.scene().demonstration.file, file);

  // Without the old duration nothing moves, and the scene says why it cannot run.
  EXPECT_EQ(doc.import_demonstration(file), 0);
  EXPECT_DOUBLE_EQ(doc.scene().via_points[0].time, time);
  EXPECT_THROW(build_problem(doc.scene()), Error);
}

TEST(ViaPointPhase, ViaPointsGivenByPhaseStay) {
  Scene s;
  ViaPoint by_time, by_phase;
  by_time.time = 1.0;
  by_phase.phase = 0.5;
  s.via_points = {by_time, by_phase};
  EXPECT_EQ(keep_via_point_phase(s, 2.0, 3.0), 1);
  EXPECT_DOUBLE_EQ(s.via_points[0].time, 1.5);
  EXPECT_DOUBLE_EQ(*s.via_points[1].phase, 0.5);
  EXPECT_EQ(keep_via_point_phase(s, 3.0, 3.0), 0);  // the same duration: nothing to move
  EXPECT_DOUBLE_EQ(s.via_points[0].time, 1.5);
}

}  // namespace
}  // namespace isoemp::editor
