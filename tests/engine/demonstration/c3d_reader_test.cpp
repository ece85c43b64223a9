#include "demonstration/c3d_reader.h"

#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "common/error.h"
#include "demonstration/csv_demonstration_reader.h"
#include "demonstration/demonstration_loader.h"
#include "engine/demonstration/c3d_writer.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

// Three markers on known paths, 20 frames; marker B loses frames 5..7.
test::C3dSpec spec(int processor, bool floats) {
  test::C3dSpec s;
  s.processor = processor;
  s.floats = floats;
  s.rate = 250.0f;
  s.units = "mm";
  s.labels = {"A", "B", "RWristTop"};
  s.analog_words = 2;
  for (int f = 0; f < 20; ++f) {
    const double x = 10.0 * f;
    s.points.push_back({{x, 100.0, -50.0}, {x + 0.3, 2.0 * f - 7.1, 400.25}, {-x, 33.0, 1e3}});
    s.valid.push_back({true, f < 5 || f > 7, true});
  }
  return s;
}

std::string write(const std::string& name, const test::C3dSpec& s) {
  const std::string path = test::temp_path(name);
  test::write_c3d(path, s);
  return path;
}

struct Variant {
  int processor;
  bool floats;
};

class C3dVariants : public ::testing::TestWithParam<Variant> {};

TEST_P(C3dVariants, ReadsLabelsRateUnitsAndPositions) {
  const test::C3dSpec s = spec(GetParam().processor, GetParam().floats);
  const std::string path = write("variant.c3d", s);
  const CaptureInfo info = read_c3d_info(path);
  EXPECT_EQ(info.format, "c3d");
  EXPECT_EQ(info.units, "mm");
  EXPECT_DOUBLE_EQ(info.rate, 250.0);
  EXPECT_EQ(info.frames, 20);
  EXPECT_EQ(info.points, (std::vector<std::string>{"A", "B", "RWristTop"}));

  for (int m = 0; m < 3; ++m) {
    const CaptureTrack t = read_c3d_track(path, {s.labels[m]});
    ASSERT_EQ(t.position.rows(), 20);
    EXPECT_DOUBLE_EQ(t.rate, 250.0);
    EXPECT_NEAR(t.t[19], 19 / 250.0, 1e-12);
    for (int f = 0; f < 20; ++f) {
      EXPECT_EQ(t.valid[f], bool(s.valid[f][m])) << m << " " << f;
      if (!t.valid[f]) continue;
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(t.position(f, k), test::c3d_stored(s, s.points[f][m][k]), 1e-9) << m << f;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(IntelDecMips, C3dVariants,
                         ::testing::Values(Variant{84, true}, Variant{84, false}, Variant{85, true},
                                           Variant{85, false}, Variant{86, true},
                                           Variant{86, false}));

TEST(C3dReader, VirtualPointIsTheMeanAndValidWhereAllAre) {
  const test::C3dSpec s = spec(84, true);
  const std::string path = write("mean.c3d", s);
  const CaptureTrack t = read_c3d_track(path, {"A", "B"});
  for (int f = 0; f < 20; ++f) {
    EXPECT_EQ(t.valid[f], f < 5 || f > 7);
    if (!t.valid[f]) continue;
    for (int k = 0; k < 3; ++k) {
      const double mean =
          0.5 * (test::c3d_stored(s, s.points[f][0][k]) + test::c3d_stored(s, s.points[f][1][k]));
      EXPECT_NEAR(t.position(f, k), mean, 1e-9);
    }
  }
}

TEST(C3dReader, LoadFillsTheGapInMetresAndCountsIt) {
  const test::C3dSpec s = spec(84, false);
  const std::string path = write("gap.c3d", s);
  DemonstrationOptions o;
  o.markers = {"B"};
  const Demonstration d = load_demonstration(path, o);
  EXPECT_EQ(d.filled_samples, 3);
  EXPECT_EQ(d.units, "mm");
  EXPECT_DOUBLE_EQ(d.rate, 250.0);
  // B moves linearly, so the filled frames are exact.
  for (int f = 0; f < 20; ++f) {
    EXPECT_NEAR(d.position(f, 0), test::c3d_stored(s, 10.0 * f + 0.3) * 1e-3, 1e-9) << f;
  }
  // 3 lost frames at 250 Hz are 12 ms: refused below that.
  o.max_gap = 0.011;
  try {
    load_demonstration(path, o);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("gap of 3 invalid samples"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("frames 6..8"), std::string::npos) << e.what();
  }
}

TEST(C3dReader, UnknownMarkerNamesTheLabels) {
  const std::string path = write("labels.c3d", spec(84, true));
  try {
    read_c3d_track(path, {"Nope"});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no marker 'Nope' (the file has: A, B, RWristTop)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_c3d_track(path, {}), Error);         // three markers: one must be chosen
  EXPECT_NO_THROW(read_c3d_track(path, {"rwristtop"}));  // case-insensitive fallback
}

std::string error_of(const std::string& path) {
  try {
    read_c3d_track(path, {"A"});
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// A file cut before its first whole frame is a clear error; cut later, its whole frames are
// read (as ezc3d does) and one warning says what the counts claimed.
TEST(C3dReader, EveryTruncationIsAClearErrorOrItsWholeFrames) {
  const test::C3dSpec s = spec(84, true);
  const std::string bytes = test::c3d_bytes(s);
  const std::string path = test::temp_path("truncated.c3d");
  // The data (from header word 9's block) ends after 20 frames of (3 * 4 + 2) floats.
  const size_t frame = 14 * 4;
  const size_t data = (static_cast<unsigned char>(bytes[16]) - 1) * 512;
  const size_t data_end = data + 20 * frame;
  for (size_t n = 0; n < bytes.size();
       n += n < 1100 || (n > data && n < data + 2 * frame) ? 1 : 37) {
    std::ofstream(path, std::ios::binary) << bytes.substr(0, n);
    const std::string what = error_of(path);
    if (n >= data_end) {
      EXPECT_EQ(what, "") << n;  // the padding after the last sample may go
      EXPECT_TRUE(read_c3d_info(path).warnings.empty()) << n;
      continue;
    }
    if (n < data + frame) {
      ASSERT_FALSE(what.empty()) << "no error at length " << n;
      EXPECT_EQ(what.rfind(path + ": byte ", 0), 0u) << what;
      EXPECT_NE(what.find("truncated"), std::string::npos) << n << ": " << what;
      if (n >= data) {
        EXPECT_NE(what.find("truncated point data: no whole frame of 56 bytes from byte " +
                            std::to_string(data)),
                  std::string::npos)
            << n << ": " << what;
      }
      continue;
    }
    ASSERT_EQ(what, "") << n;
    const long whole = static_cast<long>((n - data) / frame);
    const CaptureInfo info = read_c3d_info(path);
    EXPECT_EQ(info.frames, whole) << n;
    // A cut frame is said unless its bytes are zero (then they may be a block's padding).
    const size_t rest = (n - data) % frame;
    const bool cut = bytes.substr(n - rest, rest).find_first_not_of('\0') != std::string::npos;
    ASSERT_EQ(info.warnings.size(), 1u) << n;
    EXPECT_EQ(info.warnings[0],
              "header and POINT:FRAMES claim 20 frames, the file holds " + std::to_string(whole) +
                  (cut ? " (and " + std::to_string(rest) + " bytes of a cut frame)" : ""));
    const CaptureTrack t = read_c3d_track(path, {"RWristTop"});
    ASSERT_EQ(t.position.rows(), whole);
    EXPECT_EQ(t.warnings, info.warnings);
    EXPECT_DOUBLE_EQ(t.position(whole - 1, 0), -10.0 * (whole - 1));
  }
}

TEST(C3dReader, CorruptedFilesAreClearErrors) {
  const std::string good = test::c3d_bytes(spec(84, true));
  const std::string path = test::temp_path("corrupt.c3d");
  auto with = [&](size_t at, char value) {
    std::string b = good;
    b[at] = value;
    std::ofstream(path, std::ios::binary) << b;
    return error_of(path);
  };
  EXPECT_NE(with(1, 0x51).find("byte 1: not a C3D file"), std::string::npos);
  EXPECT_NE(with(512 + 3, 99).find("unknown processor type 99"), std::string::npos);
  EXPECT_NE(with(0, 0).find("parameter section at block 0"), std::string::npos);
  // Header frame count far beyond the data: POINT:FRAMES fits and is read (more in
  // c3d_vendor_variants_test).
  EXPECT_EQ(with(9, 0x7f), "");
  // The first parameter (USED, after the POINT group at 512 + 4) gets data type 7.
  EXPECT_NE(with(512 + 4 + 10 + 8, 7).find("data type 7"), std::string::npos);

  // Random damage never crashes and never escapes as anything but Error.
  std::mt19937 rng(3);
  for (int trial = 0; trial < 400; ++trial) {
    std::string b = good;
    for (int k = 0; k < 4; ++k) b[rng() % 1100] = static_cast<char>(rng());
    std::ofstream(path, std::ios::binary) << b;
    try {
      read_c3d_info(path);
      read_c3d_track(path, {"A"});
    } catch (const Error&) {
    }
  }
  EXPECT_NE(error_of("/no/such.c3d").find("cannot open"), std::string::npos);
}

// The real capture (README in ../shared/data/mocap): RWristTop and LWristTop against the
// independent reads, written with 5 decimals.
TEST(C3dReader, RealGearsCaptureMatchesIndependentReads) {
  const std::string dir = test::asset("../../shared/data/mocap/");
  const std::string c3d = dir + "gears_tour_average_iron.c3d";
  if (!std::filesystem::exists(c3d)) GTEST_SKIP() << "no real capture at " << c3d;
  const CaptureInfo info = read_c3d_info(c3d);
  EXPECT_EQ(info.frames, 657);
  EXPECT_DOUBLE_EQ(info.rate, 359.0);
  EXPECT_EQ(info.units, "m");
  EXPECT_EQ(info.points.size(), 38u);
  for (const auto& [marker, csv] : {std::pair<std::string, std::string>{
                                        "RWristTop", "gears_tour_average_iron_rwrist_359hz.csv"},
                                    {"LWristTop", "gears_tour_average_iron_lwrist_359hz.csv"}}) {
    if (!std::filesystem::exists(dir + csv)) GTEST_SKIP() << "no " << dir + csv;
    const CaptureTrack t = read_c3d_track(c3d, {marker});
    const Demonstration ref = read_csv_demonstration(dir + csv);
    ASSERT_EQ(t.position.rows(), ref.samples()) << marker;
    EXPECT_LT((t.position - ref.position).cwiseAbs().maxCoeff(), 6e-6) << marker;
    EXPECT_LT((t.t - ref.t).cwiseAbs().maxCoeff(), 1e-6) << marker;
  }
}

}  // namespace
}  // namespace isoemp
