#include "demonstration/trc_reader.h"

#include <fstream>

#include <gtest/gtest.h>

#include "common/error.h"
#include "demonstration/demonstration_loader.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

// Two markers at 60 Hz in mm; Wrist is lost in frames 3 and 4 (empty cells).
std::string trc_text(int frames = 6, const std::string& units = "mm") {
  std::string text =
      "PathFileType\t4\t(X/Y/Z)\tswing.trc\n"
      "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
      "OrigNumFrames\n"
      "60.00\t60.00\t" +
      std::to_string(frames) + "\t2\t" + units + "\t60.00\t1\t" + std::to_string(frames) +
      "\n"
      "Frame#\tTime\tWrist\t\t\tElbow\t\t\n"
      "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
      "\n";
  for (int f = 0; f < frames; ++f) {
    const double t = f / 60.0;
    const bool lost = f == 2 || f == 3;
    text += std::to_string(f + 1) + "\t" + std::to_string(t) + "\t";
    text += lost ? "\t\t" : std::to_string(100.0 + f) + "\t" + std::to_string(2.5 * f) + "\t-7";
    text += "\t" + std::to_string(-1.0 * f) + "\t0.125\t" + std::to_string(3.0 * f) + "\n";
  }
  return text;
}

TEST(TrcReader, ReadsHeaderMarkersAndPositions) {
  const std::string path = test::write_temp_file("ok.trc", trc_text());
  const CaptureInfo info = read_trc_info(path);
  EXPECT_EQ(info.format, "trc");
  EXPECT_DOUBLE_EQ(info.rate, 60.0);
  EXPECT_EQ(info.units, "mm");
  EXPECT_EQ(info.frames, 6);
  EXPECT_EQ(info.points, (std::vector<std::string>{"Wrist", "Elbow"}));
  ASSERT_EQ(info.valid_fraction.size(), 2u);  // what the editor's marker picker shows
  EXPECT_DOUBLE_EQ(info.valid_fraction[0], 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(info.valid_fraction[1], 1.0);

  const CaptureTrack elbow = read_trc_track(path, {"Elbow"});
  for (int f = 0; f < 6; ++f) {
    EXPECT_TRUE(elbow.valid[f]);
    EXPECT_NEAR(elbow.position(f, 0), -1.0 * f, 1e-9);
    EXPECT_NEAR(elbow.position(f, 1), 0.125, 1e-9);
    EXPECT_NEAR(elbow.position(f, 2), 3.0 * f, 1e-9);
  }
  const CaptureTrack wrist = read_trc_track(path, {"Wrist"});
  EXPECT_FALSE(wrist.valid[2]);
  EXPECT_FALSE(wrist.valid[3]);
  EXPECT_TRUE(wrist.valid[4]);
  EXPECT_NEAR(wrist.position(5, 1), 12.5, 1e-9);

  // Loaded: metres, the lost frames filled on the straight line between their neighbours.
  DemonstrationOptions o;
  o.markers = {"Wrist"};
  const Demonstration d = load_demonstration(path, o);
  EXPECT_EQ(d.filled_samples, 2);
  for (int f = 0; f < 6; ++f) {
    EXPECT_NEAR(d.position(f, 0), (100.0 + f) * 1e-3, 1e-9) << f;
    EXPECT_NEAR(d.position(f, 1), 2.5 * f * 1e-3, 1e-9) << f;
  }
  // The mean of both markers is lost where either is.
  const CaptureTrack mean = read_trc_track(path, {"Wrist", "Elbow"});
  EXPECT_FALSE(mean.valid[3]);
  EXPECT_NEAR(mean.position(0, 2), 0.5 * (-7 + 0), 1e-9);
}

void expect_error(const std::string& text, const std::string& fragment) {
  const std::string path = test::write_temp_file("bad.trc", text);
  try {
    read_trc_track(path, {"Wrist"});
    ADD_FAILURE() << "no error, expected " << fragment;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
  }
}

TEST(TrcReader, TruncatedAndMalformedFilesNameTheLine) {
  const std::string good = trc_text();
  expect_error("", "bad.trc:1: file ends before the PathFileType line");
  expect_error("hello\n", "bad.trc:1: expected a TRC file");
  expect_error(good.substr(0, good.find("Frame#")), "bad.trc:4: file ends before the marker");
  // Cut in the data: fewer rows than NumFrames.
  const size_t cut = good.rfind("\n", good.size() - 2);
  expect_error(good.substr(0, cut + 1), "file ends after 5 frames, but NumFrames is 6");
  std::string bad = good;
  bad.replace(bad.find("\t-7"), 3, "\tx7");
  expect_error(bad, "bad.trc:7: marker 'Wrist' Z: 'x7' is not a number");
  bad = good;
  bad.replace(bad.find("60.00"), 5, "fast");
  expect_error(bad, "bad.trc:3: header DataRate: expected a number, got 'fast'");
  bad = good;
  bad.replace(bad.find("\t2\tmm"), 2, "\t3");
  expect_error(bad, "bad.trc:4: 2 marker names, but NumMarkers is 3");
  EXPECT_NO_THROW(read_trc_track(test::write_temp_file("good.trc", good), {"Wrist"}));
}

}  // namespace
}  // namespace isoemp
