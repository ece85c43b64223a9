// isoemp import, and a scene whose demonstration is a C3D file, end to end.
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "demonstration/csv_demonstration_reader.h"
#include "engine/demonstration/c3d_writer.h"
#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

// The letter "a" (assets/demos) as marker "Pen" of a y-up capture in mm at 120 Hz, beside a
// second marker; Pen is lost for three frames.
test::C3dSpec letter_capture() {
  const Demonstration letter = read_csv_demonstration(test::asset("demos/letter_a.csv"));
  test::C3dSpec s;
  s.rate = 120.0f;
  s.units = "mm";
  s.labels = {"Pen", "Elbow"};
  s.descriptions = {"pen tip", ""};
  for (int f = 0; f < letter.samples(); ++f) {
    const Eigen::Vector3d p = letter.position.row(f).transpose() * 1000.0;
    // Demonstration (x, y, z) z-up is capture (x, z, -y) y-up.
    s.points.push_back({{p.x(), p.z(), -p.y()}, {0, 0, 0}});
    s.valid.push_back({f < 40 || f > 42, true});
  }
  return s;
}

TEST(ImportCommand, ListsAndConvertsAC3dMarker) {
  const std::string c3d = test::temp_path("letter.c3d");
  test::write_c3d(c3d, letter_capture());
  std::string out, err;
  ASSERT_EQ(isoemp::test::run_isoemp("import " + c3d + " --list", &err, &out), 0) << err;
  for (const char* line : {"format: c3d (Intel, float data)", "rate: 120 Hz", "units: mm",
                           "markers (2): label, valid frames, description\n",
                           "  Pen     98.8 %  pen tip\n", "  Elbow  100.0 %\n"}) {
    EXPECT_NE(out.find(line), std::string::npos) << line << " in\n" << out;
  }
  const std::string csv = test::temp_path("letter_import.csv");
  ASSERT_EQ(isoemp::test::run_isoemp(
                "import " + c3d + " --marker Pen --up y --resample 100 --out " + csv, &err, &out),
            0)
      << err;
  EXPECT_NE(out.find("100 samples"), std::string::npos) << out;
  EXPECT_NE(out.find("3 invalid filled"), std::string::npos) << out;
  EXPECT_EQ(isoemp::test::read_text_file(csv).substr(0, 8), "t,x,y,z\n");
  const Demonstration d = read_csv_demonstration(csv);
  const Demonstration letter = read_csv_demonstration(test::asset("demos/letter_a.csv"));
  ASSERT_EQ(d.samples(), 100);
  EXPECT_NEAR(d.duration(), letter.duration(), 1e-6);
  EXPECT_NEAR(d.position(0, 0), letter.position(0, 0), 1e-6);
  EXPECT_NEAR(d.position(99, 1), letter.position(letter.samples() - 1, 1), 1e-6);
  EXPECT_NEAR(d.position(50, 2), 0.0, 1e-6);
  // --origin first: the first sample at 0, the path otherwise the same.
  const std::string moved = test::temp_path("letter_import_first.csv");
  ASSERT_EQ(isoemp::test::run_isoemp(
                "import " + c3d + " --marker Pen --up y --origin first --out " + moved, &err, &out),
            0)
      << err;
  const std::string kept = test::temp_path("letter_import_file.csv");
  ASSERT_EQ(isoemp::test::run_isoemp("import " + c3d + " --marker Pen --up y --out " + kept), 0);
  const Demonstration f = read_csv_demonstration(moved);
  const Demonstration g = read_csv_demonstration(kept);
  EXPECT_NEAR(f.position.row(0).norm(), 0.0, 1e-9);
  EXPECT_NEAR((f.position.row(120) - (g.position.row(120) - g.position.row(0))).norm(), 0.0, 1e-9);
  EXPECT_EQ(isoemp::test::run_isoemp("import " + c3d + " --origin middle --out " + moved, &err), 2);
}

TEST(ImportCommand, BadInputIsOneLineAndStatus2) {
  const std::string c3d = test::temp_path("letter_bad.c3d");
  test::write_c3d(c3d, letter_capture());
  const std::string csv = test::temp_path("never.csv");
  std::string err;
  EXPECT_EQ(isoemp::test::run_isoemp("import " + c3d + " --marker Nose --out " + csv, &err), 2);
  EXPECT_NE(err.find("no marker 'Nose' (the file has: Pen, Elbow)"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(
      isoemp::test::run_isoemp("import " + c3d + " --marker Pen --max-gap 0.01 --out " + csv, &err),
      2);
  EXPECT_NE(err.find("longer than max_gap"), std::string::npos) << err;
  // Cut inside the first frame (header word 9: the data's block): nothing to read.
  const std::string bytes = isoemp::test::read_text_file(c3d);
  const size_t data = (static_cast<unsigned char>(bytes[16]) - 1) * 512;
  std::ofstream(c3d, std::ios::binary) << bytes.substr(0, data + 20);
  EXPECT_EQ(isoemp::test::run_isoemp("import " + c3d + " --marker Pen --out " + csv, &err), 2);
  EXPECT_NE(err.find(": byte " + std::to_string(data) +
                     ": truncated point data: no whole frame of 32 bytes"),
            std::string::npos)
      << err;
  // All the counts agree on more than the file holds: they are named.
  EXPECT_NE(err.find("the header (frames 1..240) says 240, POINT:FRAMES says 240"),
            std::string::npos)
      << err;
  EXPECT_EQ(
      isoemp::test::run_isoemp("import " + c3d + " --marker Pen --joint Hand --out " + csv, &err),
      2);
  EXPECT_FALSE(std::filesystem::exists(csv));
}

// The Optotrak layout: the header and POINT:FRAMES both claim 1149 frames, the file holds 29.
// The 29 are converted, with one warning line; --list says the same.
TEST(ImportCommand, CountsClaimingMoreFramesThanTheFileHoldsReadWhatItHolds) {
  test::C3dSpec s = letter_capture();
  s.points.resize(29);
  s.valid.resize(29);
  s.header_last = 1149;
  s.frames = 1149;
  const std::string c3d = test::temp_path("optotrak.c3d");
  test::write_c3d(c3d, s);
  const std::string warning = "header and POINT:FRAMES claim 1149 frames, the file holds 29";
  std::string out, err;
  ASSERT_EQ(isoemp::test::run_isoemp("import " + c3d + " --list", &err, &out), 0) << err;
  EXPECT_NE(out.find("frames: 29\n"), std::string::npos) << out;
  EXPECT_NE(out.find("\nnote: " + warning + "\n"), std::string::npos) << out;
  const std::string csv = test::temp_path("optotrak.csv");
  ASSERT_EQ(
      isoemp::test::run_isoemp("import " + c3d + " --marker Pen --up y --out " + csv, &err, &out),
      0)
      << err;
  EXPECT_EQ(err, c3d + ": warning: " + warning + "\n");
  EXPECT_NE(out.find("29 samples over 0.233333 s"), std::string::npos) << out;
  const Demonstration d = read_csv_demonstration(csv);
  const Demonstration letter = read_csv_demonstration(test::asset("demos/letter_a.csv"));
  ASSERT_EQ(d.samples(), 29);
  EXPECT_NEAR(d.position(28, 0), letter.position(28, 0), 1e-6);

  // A scene on the file runs on the 29 frames and says so too.
  const std::string dir = test::temp_path("optotrak_scene");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/scene.json") << R"({
    "robot": {"urdf": ")" + test::asset("robots/planar3r.urdf") +
                                            R"("},
    "demonstration": {"file": ")" + c3d + R"(", "marker": "Pen", "up_axis": "y"},
    "location": {"xyz": [0.98, 0.35, 0.0]}, "shape": {"basis": 5}, "ik": {"q0": [0.3, 0.5, 0.5]},
    "optimizer": {"rollouts": 2, "updates": 1, "seed": 1}
  })";
  ASSERT_EQ(
      isoemp::test::run_isoemp("run " + dir + "/scene.json --quiet --out " + dir + "/out", &err), 0)
      << err;
  EXPECT_EQ(err.find(c3d + ": warning: " + warning + "\n"), 0u) << err;
  const auto summary =
      nlohmann::json::parse(isoemp::test::read_text_file(dir + "/out/summary.json"));
  EXPECT_EQ(summary["path_samples"].get<int>(), 29);
}

// A vendor's export: the header overstates the frames, a label repeats, Vicon's subject
// prefixes; --list says all of it, and a pattern follows the mean of its matches.
TEST(ImportCommand, ListsWhatAVendorFileDisagreesOnAndFollowsAPattern) {
  test::C3dSpec s = letter_capture();
  s.labels = {"Subject01:Pen", "Subject01:Pen"};
  s.descriptions = {"tip", "tip again"};
  s.header_last = 1149;
  s.company = "Vicon";
  s.software = "Nexus";
  for (auto& row : s.points) row[1] = row[0] + Eigen::Vector3d(0, 20.0, 0);
  const std::string c3d = test::temp_path("vendor.c3d");
  test::write_c3d(c3d, s);
  std::string out, err;
  ASSERT_EQ(isoemp::test::run_isoemp("import " + c3d + " --list", &err, &out), 0) << err;
  for (const char* line :
       {"manufacturer: Vicon, Nexus\n", "frames: 240\n",
        "note: frames: the header (frames 1..1149) says 1149, POINT:FRAMES says 240",
        "  Subject01:Pen     98.8 %  tip\n",
        "  Subject01:Pen_2  100.0 %  tip again  (a repeat of 'Subject01:Pen' in the file, "
        "renamed)\n"}) {
    EXPECT_NE(out.find(line), std::string::npos) << line << " in\n" << out;
  }
  const std::string csv = test::temp_path("vendor.csv");
  ASSERT_EQ(isoemp::test::run_isoemp(
                "import " + c3d + " --markers 'Subject01:*Pen*' --up y --out " + csv, &err, &out),
            0)
      << err;
  EXPECT_NE(out.find("the mean of 2 markers: Subject01:Pen, Subject01:Pen_2\n"), std::string::npos)
      << out;
  const Demonstration d = read_csv_demonstration(csv);
  const Demonstration letter = read_csv_demonstration(test::asset("demos/letter_a.csv"));
  ASSERT_EQ(d.samples(), letter.samples());
  // Capture y (up) +20 mm on the second marker: +10 mm in z on the mean.
  EXPECT_NEAR(d.position(0, 2), letter.position(0, 2) + 0.010, 1e-6);

  EXPECT_EQ(
      isoemp::test::run_isoemp("import " + c3d + " --markers 'Subject02:*' --out " + csv, &err), 2);
  EXPECT_NE(err.find("no marker matches 'Subject02:*' (nearest: Subject01:Pen, Subject01:Pen_2; "
                     "the file has: Subject01:Pen, Subject01:Pen_2)"),
            std::string::npos)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST(ImportCommand, SceneWithAC3dDemonstrationRunsEndToEnd) {
  const std::string dir = test::temp_path("c3d_scene");
  std::filesystem::create_directories(dir);
  test::write_c3d(dir + "/letter.c3d", letter_capture());
  std::ofstream(dir + "/scene.json") << R"({
    "name": "letter_c3d",
    "robot": {"urdf": ")" + test::asset("robots/planar3r.urdf") +
                                            R"("},
    "demonstration": {"file": "letter.c3d", "marker": "Pen", "up_axis": "y",
                      "resample": {"samples": 120}, "max_gap": 0.05},
    "location": {"xyz": [0.98, 0.35, 0.0], "sigma": [0.03, 0.03, 0, 0, 0, 0.05],
                 "locked": ["z", "roll", "pitch"]},
    "shape": {"basis": 10, "sigma": 0.01},
    "ik": {"q0": [0.3, 0.5, 0.5]},
    "optimizer": {"rollouts": 4, "updates": 2, "seed": 1}
  })";
  std::string err;
  ASSERT_EQ(
      isoemp::test::run_isoemp("run " + dir + "/scene.json --quiet --out " + dir + "/out", &err), 0)
      << err;
  const auto summary =
      nlohmann::json::parse(isoemp::test::read_text_file(dir + "/out/summary.json"));
  EXPECT_EQ(summary["path_samples"].get<int>(), 120);
  const std::string joints = isoemp::test::read_text_file(dir + "/out/path.csv");
  EXPECT_EQ(std::count(joints.begin(), joints.end(), '\n'), 121);  // the search's samples
  // The results' copy of the scene keeps the demonstration keys.
  const auto used = nlohmann::json::parse(isoemp::test::read_text_file(dir + "/out/scene.json"));
  EXPECT_EQ(used["demonstration"]["marker"], "Pen");
  EXPECT_EQ(used["demonstration"]["up_axis"], "y");
  EXPECT_EQ(used["demonstration"]["resample"]["samples"], 120);
}

// A scene's "markers" take patterns too: the run follows the mean of the matches, and a
// pattern that matches nothing stops the run with the nearest labels.
TEST(ImportCommand, SceneMarkersTakeAPattern) {
  const std::string dir = test::temp_path("c3d_pattern_scene");
  std::filesystem::create_directories(dir);
  test::C3dSpec s = letter_capture();
  s.labels = {"Subject01:Pen", "Subject01:PenBack"};
  for (auto& row : s.points) row[1] = row[0];
  test::write_c3d(dir + "/letter.c3d", s);
  auto scene = [&](const std::string& pattern) {
    std::ofstream(dir + "/scene.json") << R"({
      "name": "letter_pattern",
      "robot": {"urdf": ")" + test::asset("robots/planar3r.urdf") +
                                              R"("},
      "demonstration": {"file": "letter.c3d", "markers": [")" +
                                              pattern + R"("], "up_axis": "y",
                        "resample": {"samples": 60}, "max_gap": 0.05},
      "location": {"xyz": [0.98, 0.35, 0.0], "sigma": [0.03, 0.03, 0, 0, 0, 0.05],
                   "locked": ["z", "roll", "pitch"]},
      "shape": {"basis": 10, "sigma": 0.01},
      "ik": {"q0": [0.3, 0.5, 0.5]},
      "optimizer": {"rollouts": 2, "updates": 1, "seed": 1}
    })";
  };
  std::string err;
  scene("Subject01:Pen*");
  ASSERT_EQ(
      isoemp::test::run_isoemp("run " + dir + "/scene.json --quiet --out " + dir + "/out", &err), 0)
      << err;
  const auto summary =
      nlohmann::json::parse(isoemp::test::read_text_file(dir + "/out/summary.json"));
  EXPECT_EQ(summary["path_samples"].get<int>(), 60);
  scene("Subject01:*Elbow*");
  EXPECT_EQ(
      isoemp::test::run_isoemp("run " + dir + "/scene.json --quiet --out " + dir + "/out2", &err),
      2);
  EXPECT_NE(err.find("no marker matches 'Subject01:*Elbow*'"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

}  // namespace
}  // namespace isoemp
