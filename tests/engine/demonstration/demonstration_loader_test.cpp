#include "demonstration/demonstration_loader.h"

#include <fstream>

#include <gtest/gtest.h>

#include "common/error.h"
#include "demonstration/csv_demonstration_reader.h"
#include "engine/demonstration/c3d_writer.h"
#include "scene/scene.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(DemonstrationLoader, FormatFromTheExtensionOrGiven) {
  EXPECT_EQ(demonstration_format("a/b.C3D", "", "s"), "c3d");
  EXPECT_EQ(demonstration_format("b.trc", "", "s"), "trc");
  EXPECT_EQ(demonstration_format("b.bvh", "", "s"), "bvh");
  EXPECT_EQ(demonstration_format("b.txt", "csv", "s"), "csv");
  EXPECT_NE(error_of([] { demonstration_format("b.txt", "", "s"); }).find("cannot tell the format"),
            std::string::npos);
  EXPECT_NE(error_of([] { demonstration_format("b.csv", "fbx", "s"); }).find("format 'fbx'"),
            std::string::npos);
}

TEST(DemonstrationLoader, CsvWithOrientationRateAndUnits) {
  // Quaternion columns, no time column (a rate given), millimetres stated in a comment.
  const std::string q =
      test::write_temp_file("q.csv",
                            "# units: mm\nx,y,z,qw,qx,qy,qz\n1,2,3,1,0,0,0\n4,,6,0,0,0,1\n"
                            "7,8,9,0,0,0,2\n");
  DemonstrationOptions o;
  o.rate = 50;
  const CaptureTrack t = read_capture_track(q, o);
  EXPECT_EQ(t.units, "mm");
  EXPECT_DOUBLE_EQ(t.rate, 50);
  EXPECT_FALSE(t.valid[1]);
  const Demonstration d = load_demonstration(q, o);
  EXPECT_EQ(d.filled_samples, 1);
  EXPECT_NEAR(d.position(1, 1), 0.005, 1e-12);
  EXPECT_NEAR(d.t[2], 0.04, 1e-12);
  ASSERT_TRUE(d.has_orientation());
  EXPECT_NEAR(d.orientation[2].z(), 1.0, 1e-12);  // normalized
  // Rotation vectors.
  const std::string r =
      test::write_temp_file("r.csv", "t,x,y,z,rx,ry,rz\n0,0,0,0,0,0,1.5\n0.5,1,1,1,0,0,0\n");
  const Demonstration e = load_demonstration(r, {});
  EXPECT_NEAR(e.orientation[0].angularDistance(Eigen::Quaterniond::Identity()), 1.5, 1e-12);
  EXPECT_NE(error_of([&] {
              load_demonstration(test::write_temp_file("h.csv", "t,x,y,z,qw,qx\n"), {});
            }).find("an orientation needs the columns"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load_demonstration(test::write_temp_file("n.csv", "x,y,z\n1,2,3\n4,5,6\n"), {});
            }).find("header has no column 't'"),
            std::string::npos);
  // The project's plain CSV reads as before.
  const Demonstration plain = read_csv_demonstration(test::asset("demos/letter_a.csv"));
  const Demonstration same = load_demonstration(test::asset("demos/letter_a.csv"), {});
  EXPECT_EQ(plain.position, same.position);
  EXPECT_EQ(plain.t, same.t);
}

TEST(DemonstrationLoader, SelectionMustSuitTheFormat) {
  const std::string csv = test::write_temp_file("sel.csv", "t,x,y,z\n0,0,0,0\n1,1,1,1\n");
  DemonstrationOptions o;
  o.markers = {"A"};
  EXPECT_NE(error_of([&] { load_demonstration(csv, o); }).find("no marker to choose"),
            std::string::npos);
  o.markers = {};
  o.joint = "Hand";
  EXPECT_NE(error_of([&] { load_demonstration(csv, o); }).find("joints are for BVH files"),
            std::string::npos);
}

std::string scene_with(const std::string& demonstration) {
  return test::write_temp_file(
      "demo_scene.json",
      R"({"robot": {"urdf": "r.urdf"}, "demonstration": )" + demonstration + "}");
}

TEST(DemonstrationScene, ReadsEveryKeyAndWritesThemBack) {
  const std::string path = scene_with(
      R"({"file": "swing.c3d", "markers": ["LWristTop", "RWristTop"], "up_axis": "y",
          "units": "mm", "trim": {"start": 0.5, "end": 1.5}, "resample": {"samples": 360},
          "max_gap": 0.05, "smooth": 5})");
  const Scene s = load_scene(path);
  const DemonstrationOptions& o = s.demonstration.options;
  EXPECT_EQ(o.format, "c3d");
  EXPECT_EQ(o.markers, (std::vector<std::string>{"LWristTop", "RWristTop"}));
  EXPECT_EQ(o.up_axis, "y");
  EXPECT_EQ(o.units, "mm");
  EXPECT_DOUBLE_EQ(*o.trim.start, 0.5);
  EXPECT_DOUBLE_EQ(*o.trim.end, 1.5);
  EXPECT_EQ(*o.resample.samples, 360);
  EXPECT_DOUBLE_EQ(o.max_gap, 0.05);
  EXPECT_EQ(o.smooth, 5);
  const std::string text = scene_to_json(s);
  const std::string again = test::write_temp_file("demo_scene_again.json", text);
  EXPECT_EQ(scene_to_json(load_scene(again)), text);

  const Scene b = load_scene(scene_with(
      R"({"file": "walk.bvh", "joint": "Hand", "trim": {"first_frame": 2, "last_frame": 9},
          "resample": {"rate": 120}})"));
  EXPECT_EQ(b.demonstration.options.format, "bvh");
  EXPECT_EQ(*b.demonstration.options.trim.first_frame, 2);
  EXPECT_DOUBLE_EQ(*b.demonstration.options.resample.rate, 120);
  const std::string btext = scene_to_json(b);
  EXPECT_EQ(scene_to_json(load_scene(test::write_temp_file("b_again.json", btext))), btext);
}

TEST(DemonstrationScene, FieldErrorsNameTheJsonPath) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"file": "a.xyz"})", "demonstration.format: cannot tell the format"},
      {R"({"file": "a.c3d", "format": "fbx"})", "demonstration.format: expected \"csv\""},
      {R"({"file": "a.c3d", "marker": "A", "joint": "B"})", "give one of marker, markers or joint"},
      {R"({"file": "a.c3d", "markers": []})", "demonstration.markers: expected a list"},
      {R"({"file": "a.c3d", "up_axis": "q"})", "demonstration.up_axis: expected \"x\""},
      {R"({"file": "a.c3d", "units": "in"})", "demonstration.units: expected \"m\""},
      {R"({"file": "a.c3d", "trim": {"start": 1, "first_frame": 2}})", "demonstration.trim:"},
      {R"({"file": "a.c3d", "trim": {"start": 2, "end": 1}})", "an end after the start"},
      {R"({"file": "a.c3d", "resample": {}})", "demonstration.resample: expected {\"rate\""},
      {R"({"file": "a.c3d", "resample": {"samples": 1}})", "demonstration.resample.samples"},
      {R"({"file": "a.c3d", "max_gap": -1})", "demonstration.max_gap: expected a number >= 0"},
      {R"({"file": "a.c3d", "smooth": 4})", "demonstration.smooth: expected an odd window"},
      {R"({"file": "a.c3d", "mark": "A"})", "demonstration.mark: unknown key"},
  };
  for (const auto& [json, message] : cases) {
    const std::string text = json;  // C++17 lambdas cannot capture a structured binding
    const std::string what = error_of([&] { load_scene(scene_with(text)); });
    EXPECT_NE(what.find(message), std::string::npos) << json << " -> " << what;
  }
}

}  // namespace
}  // namespace isoemp
