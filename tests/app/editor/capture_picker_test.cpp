// The Scene tab's marker and joint picker, without a window: the listing of a real C3D (label,
// valid fraction, description), the filter, a mean of two markers and its preview at frame D
// with the filled samples marked; a BVH's joints as a tree.
#include "capture_picker.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "common/error.h"
#include "editor_document.h"
#include "support/test_paths.h"

namespace isoemp::editor {
namespace {

std::string real_c3d() {
  return test::asset("../../shared/data/mocap/gears_tour_average_iron.c3d");
}

TEST(CapturePicker, ListsTheMarkersOfARealCaptureFiltersAndTakesTheMeanOfTwo) {
  if (!std::filesystem::exists(real_c3d())) GTEST_SKIP() << "no real capture at " << real_c3d();
  EditorDocument doc;
  doc.open(test::asset("scenes/golf_lwr4.json"));
  doc.import_demonstration(real_c3d());
  CapturePicker picker;
  picker.load(doc.scene());
  const CaptureInfo& info = picker.info();
  EXPECT_TRUE(needs_picker(info));
  EXPECT_FALSE(picker.joints());
  ASSERT_EQ(info.points.size(), 38u);
  ASSERT_EQ(info.valid_fraction.size(), 38u);
  EXPECT_EQ(picker.visible().size(), 38u);
  EXPECT_FALSE(picker.preview().error.empty());  // nothing chosen yet

  picker.filter = "wRiSt";  // case ignored
  std::vector<std::string> shown;
  for (int i : picker.visible()) shown.push_back(info.points[i]);
  EXPECT_NE(std::find(shown.begin(), shown.end(), "LWristTop"), shown.end());
  EXPECT_NE(std::find(shown.begin(), shown.end(), "RWristTop"), shown.end());
  for (const std::string& s : shown) EXPECT_NE(s.find("Wrist"), std::string::npos) << s;

  const auto index = [&](const std::string& label) {
    return static_cast<int>(std::find(info.points.begin(), info.points.end(), label) -
                            info.points.begin());
  };
  picker.toggle(index("LWristTop"));
  picker.toggle(index("RWristTop"));
  EXPECT_EQ(picker.chosen_labels().size(), 2u);
  const CapturePicker::Preview& p = picker.preview();
  ASSERT_TRUE(p.error.empty()) << p.error;
  ASSERT_EQ(p.points.size(), 657u);
  // A dropped capture starts at frame D (origin "first").
  EXPECT_LT((p.points.front() - doc.scene().location.xyz).norm(), 1e-9);

  const Scene applied = picker.applied(doc.scene());
  EXPECT_EQ(applied.demonstration.options.markers,
            (std::vector<std::string>{"LWristTop", "RWristTop"}));
  picker.toggle(index("LWristTop"));  // ticking again removes it
  EXPECT_EQ(picker.chosen_labels(), (std::vector<std::string>{"RWristTop"}));
  EXPECT_THROW(picker.choose_labels({"NoSuchMarker"}), Error);
}

TEST(CapturePicker, MarksTheSamplesThatPreparationFilled) {
  if (!std::filesystem::exists(real_c3d())) GTEST_SKIP() << "no real capture at " << real_c3d();
  EditorDocument doc;
  doc.open(test::asset("scenes/golf_lwr4.json"));
  doc.import_demonstration(real_c3d());
  CapturePicker picker;
  picker.load(doc.scene());
  picker.choose_labels({"WaistRight"});  // valid in 98.8 % of the frames
  const CapturePicker::Preview& p = picker.preview();
  ASSERT_TRUE(p.error.empty()) << p.error;
  const int lost = static_cast<int>(std::lround((1.0 - picker.info().valid_fraction[2]) * 657));
  EXPECT_GT(p.filled_count, 0);
  EXPECT_EQ(p.filled_count, lost);
  EXPECT_EQ(std::count(p.filled.begin(), p.filled.end(), true), p.filled_count);
}

const char* kBvh = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Spine
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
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
  JOINT LeftLeg
  {
    OFFSET -5 -10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 -40 0
    }
  }
}
MOTION
Frames: 3
Frame Time: 0.01
0 0 0 0 0 0 0 0 0 0 0 0 0 0 0
1 0 0 0 0 0 0 0 0 0 0 0 0 0 0
2 0 0 0 0 0 0 0 0 0 0 0 0 0 0
)";

TEST(CapturePicker, ListsTheJointsOfABvhAsATreeAndPicksOne) {
  const std::string bvh = test::write_temp_file("picker.bvh", kBvh);
  EditorDocument doc;
  doc.open(test::asset("scenes/golf_lwr4.json"));
  doc.import_demonstration(bvh);
  CapturePicker picker;
  picker.load(doc.scene());
  ASSERT_TRUE(picker.joints());
  EXPECT_TRUE(needs_picker(picker.info()));
  const auto& names = picker.info().points;
  const auto index = [&](const std::string& label) {
    return static_cast<int>(std::find(names.begin(), names.end(), label) - names.begin());
  };
  const std::vector<int> roots = picker.children(-1);
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_EQ(names[roots[0]], "Hips");
  EXPECT_EQ(picker.children(index("Hips")), (std::vector<int>{index("Spine"), index("LeftLeg")}));
  EXPECT_EQ(picker.children(index("Spine")), (std::vector<int>{index("RightHand")}));

  picker.filter = "hand";  // the matches (RightHand, its end site) and the joints above them
  const std::vector<int> shown = picker.visible();
  for (const char* name : {"Hips", "Spine", "RightHand"})
    EXPECT_NE(std::find(shown.begin(), shown.end(), index(name)), shown.end()) << name;
  EXPECT_EQ(std::find(shown.begin(), shown.end(), index("LeftLeg")), shown.end());
  for (int i : shown) {
    const bool above = names[i] == "Hips" || names[i] == "Spine";
    EXPECT_TRUE(above || names[i].find("Hand") != std::string::npos) << names[i];
  }

  picker.toggle(index("Spine"));
  picker.toggle(index("RightHand"));  // one joint: the last click wins
  EXPECT_EQ(picker.chosen_labels(), (std::vector<std::string>{"RightHand"}));
  ASSERT_TRUE(picker.preview().error.empty()) << picker.preview().error;
  EXPECT_EQ(picker.preview().points.size(), 3u);
  EXPECT_EQ(picker.applied(doc.scene()).demonstration.options.joint, "RightHand");
}

}  // namespace
}  // namespace isoemp::editor
