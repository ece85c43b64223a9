#include "demonstration/demonstration_preparation.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/error.h"

namespace isoemp {
namespace {

// A straight line at constant speed, 11 frames at 10 Hz, in mm, y up.
CaptureTrack line_track() {
  CaptureTrack t;
  t.source = "line.c3d";
  t.units = "mm";
  t.rate = 10;
  t.t = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  t.position.resize(11, 3);
  for (int i = 0; i < 11; ++i) t.position.row(i) << 100.0 * i, 1000.0 + 10.0 * i, -20.0 * i;
  t.valid.assign(11, true);
  return t;
}

std::string error_of(const CaptureTrack& t, const DemonstrationOptions& o) {
  try {
    prepare_demonstration(t, o);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(DemonstrationPreparation, UnitsAndUpAxis) {
  DemonstrationOptions o;
  o.up_axis = "y";
  const Demonstration d = prepare_demonstration(line_track(), o);
  // y-up (x, y, z) -> z-up (x, -z, y), mm -> m.
  EXPECT_NEAR(d.position(3, 0), 0.3, 1e-12);
  EXPECT_NEAR(d.position(3, 1), 0.06, 1e-12);
  EXPECT_NEAR(d.position(3, 2), 1.03, 1e-12);
  EXPECT_EQ(d.units, "mm");
  EXPECT_DOUBLE_EQ(d.rate, 10);
  o.up_axis = "x";  // (x, y, z) -> (-z, y, x)
  const Demonstration e = prepare_demonstration(line_track(), o);
  EXPECT_NEAR(e.position(3, 0), 0.06, 1e-12);
  EXPECT_NEAR(e.position(3, 2), 0.3, 1e-12);
  o.up_axis = "z";
  o.units = "cm";
  EXPECT_NEAR(prepare_demonstration(line_track(), o).position(3, 0), 3.0, 1e-12);
  o.units = "furlong";
  EXPECT_NE(error_of(line_track(), o).find("units 'furlong' are not known"), std::string::npos);
  o.units = "";
  o.up_axis = "w";
  EXPECT_NE(error_of(line_track(), o).find("up axis 'w'"), std::string::npos);
}

TEST(DemonstrationPreparation, OrientationTurnsWithTheUpAxis) {
  CaptureTrack t = line_track();
  t.orientation.assign(11, Eigen::Quaterniond::Identity());
  DemonstrationOptions o;
  o.up_axis = "y";
  const Demonstration d = prepare_demonstration(t, o);
  ASSERT_TRUE(d.has_orientation());
  // The capture's y axis is now z.
  EXPECT_LT((d.orientation[0] * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
}

TEST(DemonstrationPreparation, TrimByTimeOrFrames) {
  DemonstrationOptions o;
  o.trim.start = 0.2;
  o.trim.end = 0.7;
  Demonstration d = prepare_demonstration(line_track(), o);
  ASSERT_EQ(d.samples(), 6);
  EXPECT_DOUBLE_EQ(d.t[0], 0.0);
  EXPECT_NEAR(d.duration(), 0.5, 1e-12);
  EXPECT_NEAR(d.position(0, 0), 0.2, 1e-12);
  o.trim = {};
  o.trim.first_frame = 3;
  o.trim.last_frame = 5;
  d = prepare_demonstration(line_track(), o);
  ASSERT_EQ(d.samples(), 3);
  EXPECT_NEAR(d.position(0, 0), 0.2, 1e-12);
  o.trim.last_frame = 12;
  EXPECT_NE(error_of(line_track(), o).find("last_frame 12 is outside the file's frames 1..11"),
            std::string::npos);
  o.trim = {};
  o.trim.start = 0.95;
  EXPECT_NE(error_of(line_track(), o).find("the trim leaves 1 samples"), std::string::npos);
}

TEST(DemonstrationPreparation, ResampleToACountOrARate) {
  DemonstrationOptions o;
  o.resample.samples = 5;
  Demonstration d = prepare_demonstration(line_track(), o);
  ASSERT_EQ(d.samples(), 5);
  EXPECT_NEAR(d.dt(), 0.25, 1e-12);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(d.position(k, 0), 0.25 * k, 1e-12);  // 1 m/s
  o.resample = {};
  o.resample.rate = 120;
  d = prepare_demonstration(line_track(), o);
  ASSERT_EQ(d.samples(), 121);
  EXPECT_NEAR(d.position(7, 2), -0.02 * 10 * 7 / 120.0, 1e-12);
  EXPECT_NEAR(d.t[120], 1.0, 1e-12);
}

TEST(DemonstrationPreparation, FillsShortGapsAndRefusesLongOnes) {
  CaptureTrack t = line_track();
  t.valid[0] = false;  // held at the start
  t.valid[4] = t.valid[5] = false;
  for (int i : {0, 4, 5}) t.position.row(i).setConstant(9e9);
  DemonstrationOptions o;
  o.max_gap = 0.2;
  const Demonstration d = prepare_demonstration(t, o);
  EXPECT_EQ(d.filled_samples, 3);
  EXPECT_NEAR(d.position(0, 0), 0.1, 1e-12);
  EXPECT_NEAR(d.position(4, 0), 0.4, 1e-12);
  EXPECT_NEAR(d.position(5, 1), 1.05, 1e-12);
  o.max_gap = 0.15;
  EXPECT_NE(error_of(t, o).find("line.c3d: a gap of 2 invalid samples (0.2 s, frames 5..6) is "
                                "longer than max_gap 0.15 s"),
            std::string::npos)
      << error_of(t, o);
  t.valid.assign(11, false);
  EXPECT_NE(error_of(t, o).find("no valid sample"), std::string::npos);
}

TEST(DemonstrationPreparation, SmoothingKeepsLinesAndEndsAndDampsNoise) {
  CaptureTrack t = line_track();
  DemonstrationOptions o;
  o.smooth = 5;
  Demonstration d = prepare_demonstration(t, o);
  for (int i = 0; i < 11; ++i) EXPECT_NEAR(d.position(i, 0), 0.1 * i, 1e-12);
  t.position(5, 0) += 50;  // a 5 cm spike: a fifth of it stays
  d = prepare_demonstration(t, o);
  EXPECT_NEAR(d.position(5, 0), 0.5 + 0.01, 1e-12);
  o.smooth = 4;
  EXPECT_NE(error_of(t, o).find("odd"), std::string::npos);
}

TEST(DemonstrationPreparation, OriginAtTheFirstSampleOrTheCentroid) {
  DemonstrationOptions o;
  o.units = "m";
  const Demonstration file = prepare_demonstration(line_track(), o);
  EXPECT_DOUBLE_EQ(file.position(0, 1), 1000.0);  // as recorded
  o.origin = "first";
  const Demonstration first = prepare_demonstration(line_track(), o);
  EXPECT_DOUBLE_EQ(first.position.row(0).norm(), 0.0);
  EXPECT_NEAR(first.position(10, 0), 1000.0, 1e-9);
  EXPECT_NEAR(first.position(10, 1), 100.0, 1e-9);
  o.origin = "centroid";
  const Demonstration centroid = prepare_demonstration(line_track(), o);
  EXPECT_NEAR(centroid.position.colwise().mean().norm(), 0.0, 1e-9);
  EXPECT_NEAR(centroid.position(5, 1), 0.0, 1e-9);  // the middle of the line
  o.origin = "middle";
  EXPECT_NE(error_of(line_track(), o).find("origin 'middle'"), std::string::npos);
}

TEST(DemonstrationPreparation, RefusesNonFiniteNumbersAndTimesThatDoNotIncrease) {
  CaptureTrack t = line_track();
  t.position(4, 1) = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of(t, {}).find("line.c3d: frame 5: a coordinate is not a finite number"),
            std::string::npos)
      << error_of(t, {});
  t.valid[4] = false;  // an invalid sample may hold anything: it is filled
  EXPECT_EQ(error_of(t, {}), "");
  t = line_track();
  t.t[3] = t.t[2];
  EXPECT_NE(error_of(t, {}).find("frame 4: the time 0.2 s does not increase"), std::string::npos)
      << error_of(t, {});
  t = line_track();
  t.t[0] = std::nan("");
  EXPECT_NE(error_of(t, {}).find("frame 1: the time is not a finite number"), std::string::npos);
}

TEST(DemonstrationPreparation, RefusesMoreSamplesThanTheLimit) {
  DemonstrationOptions o;
  o.resample.samples = kMaxDemonstrationSamples + 1;
  EXPECT_NE(error_of(line_track(), o).find("samples after resampling (at most 1000000 allowed)"),
            std::string::npos);
  o.resample.samples.reset();
  o.resample.rate = 1e300;  // would overflow an int
  EXPECT_NE(error_of(line_track(), o).find("Hz gives"), std::string::npos)
      << error_of(line_track(), o);
  o.resample.rate = kMaxDemonstrationSamples - 1;  // 1 s of track: just within
  EXPECT_EQ(prepare_demonstration(line_track(), o).samples(), kMaxDemonstrationSamples);
}

}  // namespace
}  // namespace isoemp
