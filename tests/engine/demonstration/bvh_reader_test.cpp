#include "demonstration/bvh_reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "common/error.h"
#include "demonstration/demonstration_loader.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

// Root with position and rotation channels, an arm, a hand and an end site (cm).
const char* kHierarchy = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Arm
  {
    OFFSET 10 0 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT Hand
    {
      OFFSET 0 20 0
      CHANNELS 3 Zrotation Xrotation Yrotation
      End Site
      {
        OFFSET 0 5 0
      }
    }
  }
}
MOTION
Frames: 4
Frame Time: 0.008333333
)";

// 12 channel values per frame.
const double kFrames[4][12] = {{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
                               {1, 2, 3, 90, 0, 0, 0, 0, 0, 0, 0, 0},
                               {-5, 0, 2, 30, 45, -20, 0, 60, 0, 10, 0, 0},
                               {0, 100, 0, 0, 0, 90, -90, 0, 0, 0, 0, 45}};

std::string motion_text() {
  std::string text = kHierarchy;
  for (const auto& frame : kFrames) {
    for (int c = 0; c < 12; ++c) text += std::to_string(frame[c]) + (c < 11 ? " " : "\n");
  }
  return text;
}

// BVH semantics: a joint's local transform is Trans(offset or position channels) times the
// rotation channels in their listed order.
Eigen::Matrix3d zxy(const double* deg) {
  auto r = [](double d, const Eigen::Vector3d& axis) {
    return Eigen::AngleAxisd(d * M_PI / 180, axis).toRotationMatrix();
  };
  return r(deg[0], Eigen::Vector3d::UnitZ()) * r(deg[1], Eigen::Vector3d::UnitX()) *
         r(deg[2], Eigen::Vector3d::UnitY());
}

Eigen::Isometry3d expected(int frame, int depth) {
  const double* v = kFrames[frame];
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  T.linear() = zxy(v + 3);
  if (depth >= 1) {
    Eigen::Isometry3d arm = Eigen::Isometry3d::Identity();
    arm.translation() = Eigen::Vector3d(10, 0, 0);
    arm.linear() = zxy(v + 6);
    T = T * arm;
  }
  if (depth >= 2) {
    Eigen::Isometry3d hand = Eigen::Isometry3d::Identity();
    hand.translation() = Eigen::Vector3d(0, 20, 0);
    hand.linear() = zxy(v + 9);
    T = T * hand;
  }
  return T;
}

TEST(BvhReader, ListsJointsAndRate) {
  const CaptureInfo info = read_bvh_info(test::write_temp_file("list.bvh", motion_text()));
  EXPECT_EQ(info.format, "bvh");
  EXPECT_EQ(info.frames, 4);
  EXPECT_NEAR(info.rate, 120.0, 1e-3);
  EXPECT_EQ(info.units, "cm");
  ASSERT_GE(info.points.size(), 3u);
  EXPECT_EQ(info.points[0], "Hips");
  EXPECT_EQ(info.points[1], "Arm");
  EXPECT_EQ(info.points[2], "Hand");
  // The tree the editor's joint picker draws: Hips the root, Arm under Hips, Hand under Arm.
  ASSERT_EQ(info.parents.size(), info.points.size());
  EXPECT_EQ(info.parents[0], -1);
  EXPECT_EQ(info.parents[1], 0);
  EXPECT_EQ(info.parents[2], 1);
}

// assimp keeps single-precision floats: positions agree to float accuracy (1e-5 of 100 cm).
TEST(BvhReader, WorldPositionAndOrientationOfAJointPerFrame) {
  const std::string path = test::write_temp_file("motion.bvh", motion_text());
  const char* joints[3] = {"Hips", "Arm", "Hand"};
  for (int depth = 0; depth < 3; ++depth) {
    const CaptureTrack t = read_bvh_track(path, joints[depth]);
    ASSERT_EQ(t.position.rows(), 4);
    ASSERT_EQ(t.orientation.size(), 4u);
    for (int f = 0; f < 4; ++f) {
      const Eigen::Isometry3d T = expected(f, depth);
      EXPECT_LT((t.position.row(f).transpose() - T.translation()).norm(), 1e-4)
          << joints[depth] << " frame " << f << ": " << t.position.row(f);
      EXPECT_LT(t.orientation[f].angularDistance(Eigen::Quaterniond(T.linear())), 1e-5);
    }
  }
  // Loading converts the assumed cm to metres, or takes the given units.
  DemonstrationOptions o;
  o.joint = "Hand";
  const Demonstration d = load_demonstration(path, o);
  EXPECT_NEAR(d.position(3, 1), expected(3, 2).translation().y() * 0.01, 1e-6);
  EXPECT_NEAR(d.dt(), 0.008333333, 1e-7);
  o.units = "mm";
  EXPECT_NEAR(load_demonstration(path, o).position(3, 1), expected(3, 2).translation().y() * 1e-3,
              1e-6);
}

TEST(BvhReader, BadJointAndBadFilesAreClearErrors) {
  const std::string path = test::write_temp_file("joints.bvh", motion_text());
  try {
    read_bvh_track(path, "Knee");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no joint 'Knee' (the file has: Hips, Arm, Hand"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_bvh_track(path, ""), Error);
  const std::string full = motion_text();
  for (const std::string& bad :
       {full.substr(0, full.size() - 20), full.substr(0, full.find("MOTION") + 6),
        full.substr(0, 60), std::string("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n")}) {
    const std::string p = test::write_temp_file("bad.bvh", bad);
    try {
      read_bvh_track(p, "Hand");
      ADD_FAILURE() << "no error for:\n" << bad;
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(p + ": ", 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
  EXPECT_THROW(read_bvh_info("/no/such.bvh"), Error);
}

// A frame count assimp would take for about 4e9 frames (seconds of work before it runs out of
// memory: found by fuzzing), or more frames than the file has lines, is refused at once with
// the header's line.
TEST(BvhReader, FrameCountMustBeWholeAndHeld) {
  const std::string full = motion_text();
  const int line =
      1 + static_cast<int>(std::count(full.begin(), full.begin() + full.find("Frames:"), '\n'));
  for (const auto& [count, why] :
       {std::pair<std::string, std::string>{"-90", "expects a whole count, got '-90'"},
        {"4.5", "expects a whole count, got '4.5'"},
        {"99999999999", "expects a whole count, got '99999999999'"},
        {"5", "'Frames: 5', but the file holds 4 lines of frame values"}}) {
    std::string text = full;
    text.replace(text.find("Frames: 4"), 9, "Frames: " + count);
    const std::string p = test::write_temp_file("frames.bvh", text);
    try {
      read_bvh_info(p);
      ADD_FAILURE() << "no error for Frames: " << count;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), p + ":" + std::to_string(line) + ": BVH " +
                                           (why[0] == '\'' ? why : "'Frames:' " + why));
    }
  }
  // The count as written is accepted.
  EXPECT_NO_THROW(read_bvh_info(test::write_temp_file("frames.bvh", full)));
}

}  // namespace
}  // namespace isoemp
