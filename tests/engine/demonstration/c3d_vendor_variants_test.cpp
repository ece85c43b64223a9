// C3D as vendors write it: counts that disagree with the data, long captures, miscounted
// sections, label overflow, blank and repeated labels, "not seen" samples. Every file is
// written here by test::c3d_bytes, in the byte orders where the variant depends on them.
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"
#include "demonstration/c3d_reader.h"
#include "engine/demonstration/c3d_writer.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

struct Variant {
  int processor;
  bool floats;
};

void PrintTo(const Variant& v, std::ostream* os) {
  *os << v.processor << (v.floats ? " float" : " integer");
}

std::string name_of(const ::testing::TestParamInfo<Variant>& info) {
  const char* p = info.param.processor == 84 ? "Intel" : info.param.processor == 85 ? "Dec" : "Sgi";
  return std::string(p) + (info.param.floats ? "Float" : "Integer");
}

// T frames of three markers (with two analog words per frame); B lost at frames 5..7.
test::C3dSpec spec(Variant v, int T = 29) {
  test::C3dSpec s;
  s.processor = v.processor;
  s.floats = v.floats;
  s.rate = 200.0f;
  s.labels = {"A", "B", "C"};
  s.analog_words = 2;
  for (int f = 0; f < T; ++f) {
    const double x = 4.0 * f;
    s.points.push_back({{x, 100.0, -50.0}, {x + 0.5, 2.0 * f - 7.25, 400.25}, {-x, 33.0, 1e3}});
    s.valid.push_back({true, f < 5 || f > 7, true});
  }
  return s;
}

std::string write(const std::string& name, const test::C3dSpec& s) {
  const std::string path = test::temp_path(name);
  test::write_c3d(path, s);
  return path;
}

std::string all_warnings(const CaptureInfo& info) {
  std::string all;
  for (const std::string& w : info.warnings) all += w + "\n";
  return all;
}

// Header word 9: the point data's first block.
int data_block(const std::string& bytes, int processor) {
  const int hi = processor == 86 ? 16 : 17;
  return static_cast<unsigned char>(bytes[hi]) << 8 | static_cast<unsigned char>(bytes[33 - hi]);
}

std::string error_of(const std::string& path) {
  try {
    read_c3d_track(path, {"A"});
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Marker C of the spec, frame by frame, as read.
void expect_marker_c(const test::C3dSpec& s, const std::string& path, int T) {
  const CaptureTrack t = read_c3d_track(path, {"C"});
  ASSERT_EQ(t.position.rows(), T);
  for (int f = 0; f < T; ++f) {
    ASSERT_TRUE(t.valid[f]) << f;
    for (int k = 0; k < 3; ++k) {
      ASSERT_NEAR(t.position(f, k), test::c3d_stored(s, s.points[f][2][k]), 1e-9) << f;
    }
  }
}

class C3dVendorVariants : public ::testing::TestWithParam<Variant> {};

// The Optotrak case: the header claims frames 1..1149, POINT:FRAMES and the data say 29.
TEST_P(C3dVendorVariants, HeaderOverstatingTheFramesGivesWayToPointFrames) {
  test::C3dSpec s = spec(GetParam());
  s.header_last = 1149;
  const std::string path = write("overstated.c3d", s);
  const CaptureInfo info = read_c3d_info(path);
  EXPECT_EQ(info.frames, 29);
  ASSERT_EQ(info.warnings.size(), 1u) << all_warnings(info);
  EXPECT_NE(info.warnings[0].find("the header (frames 1..1149) says 1149, POINT:FRAMES says 29"),
            std::string::npos)
      << info.warnings[0];
  EXPECT_NE(info.warnings[0].find("29 read, as POINT:FRAMES says"), std::string::npos)
      << info.warnings[0];
  expect_marker_c(s, path, 29);
}

// Neither the header nor POINT:FRAMES fits: the whole frames present are read, not the zero
// frames of the last block's padding.
TEST_P(C3dVendorVariants, NoCountThatFitsReadsTheWholeFramesPresent) {
  test::C3dSpec s = spec(GetParam());
  s.header_last = 1149;
  s.frames = 40;
  const std::string path = write("nothing_fits.c3d", s);
  const CaptureInfo info = read_c3d_info(path);
  EXPECT_EQ(info.frames, 29);
  EXPECT_NE(all_warnings(info).find("POINT:FRAMES says 40; the file holds 29 whole frames"),
            std::string::npos)
      << all_warnings(info);
  expect_marker_c(s, path, 29);
}

// More than 65,535 frames, the count stored in each of the three ways; the header clipped.
TEST_P(C3dVendorVariants, LongCapturesReadEveryFrame) {
  const long T = 70000;
  test::C3dSpec s;
  s.processor = GetParam().processor;
  s.floats = GetParam().floats;
  s.scale = 0.5f;
  s.labels = {"A"};
  for (long f = 0; f < T; ++f) s.points.push_back({{double(f % 1000), double(f / 1000), 5.0}});
  s.header_last = 65535;
  auto check = [&](const std::string& how, const test::C3dSpec& v) {
    const std::string path = write("long.c3d", v);
    const CaptureInfo info = read_c3d_info(path);
    EXPECT_EQ(info.frames, T) << how;
    EXPECT_TRUE(info.warnings.empty()) << how << ": " << all_warnings(info);
    const CaptureTrack t = read_c3d_track(path, {"A"});
    ASSERT_EQ(t.position.rows(), T) << how;
    EXPECT_DOUBLE_EQ(t.position(T - 1, 0), (T - 1) % 1000) << how;
    EXPECT_DOUBLE_EQ(t.position(T - 1, 1), (T - 1) / 1000) << how;
    EXPECT_NEAR(t.t[T - 1], (T - 1) / 100.0, 1e-9) << how;
  };
  test::C3dSpec as_float = s;
  as_float.frames_type = test::C3dSpec::FramesParameter::kFloat;
  check("POINT:FRAMES as a float", as_float);
  test::C3dSpec trial = s;  // POINT:FRAMES stays at 65535; frames 233..70232
  trial.trial_fields = std::make_pair(233L, 233L + T - 1);
  check("TRIAL:ACTUAL_START_FIELD/ACTUAL_END_FIELD", trial);
  test::C3dSpec long_frames = s;
  long_frames.long_frames = T;
  check("POINT:LONG_FRAMES", long_frames);

  // Only counts clipped at 65535: what the file holds, said.
  const std::string path = write("long_clipped.c3d", s);
  const CaptureInfo info = read_c3d_info(path);
  EXPECT_EQ(info.frames, T);
  EXPECT_NE(all_warnings(info).find("POINT:FRAMES says 65535; the file holds 70000 whole frames"),
            std::string::npos)
      << all_warnings(info);
}

TEST_P(C3dVendorVariants, DataStartThatDisagreesWithTheHeader) {
  const test::C3dSpec good = spec(GetParam(), 20);
  const int real = data_block(test::c3d_bytes(good), GetParam().processor);
  auto read = [&](const test::C3dSpec& s) {
    const std::string path = write("data_start.c3d", s);
    const CaptureInfo info = read_c3d_info(path);
    EXPECT_EQ(info.frames, 20);
    expect_marker_c(s, path, 20);
    return all_warnings(info);
  };
  const std::string param = "POINT:DATA_START " + std::to_string(real);
  // The header's block is 0, inside the parameters, past the end, or a block late.
  for (int header : {0, 2, 400, real + 1}) {
    test::C3dSpec s = good;
    s.header_data_block = header;
    const std::string w = read(s);
    EXPECT_NE(w.find("the header's data block " + std::to_string(header) + " disagrees with " +
                     param + ": the data is read from block " + std::to_string(real)),
              std::string::npos)
        << header << ": " << w;
  }
  // POINT:DATA_START wrong, the header right.
  for (int wrong : {1, real + 1, 999}) {
    test::C3dSpec s = good;
    s.data_start = wrong;
    const std::string w = read(s);
    EXPECT_NE(w.find("POINT:DATA_START " + std::to_string(wrong) +
                     " disagrees with the header's data block " + std::to_string(real)),
              std::string::npos)
        << wrong << ": " << w;
  }
  // Empty blocks between the parameters and the data, both starts agreeing.
  test::C3dSpec padded = good;
  padded.padding_blocks = 2;
  EXPECT_EQ(read(padded), "");
  // Both wrong: one line naming both.
  test::C3dSpec both = good;
  both.header_data_block = 1;
  both.data_start = 999;
  const std::string e = error_of(write("data_start_bad.c3d", both));
  EXPECT_NE(e.find("byte 16: the header's data block 1 and POINT:DATA_START 999: the point data "
                   "must start after the parameter section"),
            std::string::npos)
      << e;
}

// 300 markers: LABELS and DESCRIPTIONS continue in LABELS2 and DESCRIPTIONS2, POINT:USED
// passes 255, and (as some writers do) the section's block count is stated too small.
TEST_P(C3dVendorVariants, LabelsPast255Markers) {
  test::C3dSpec s;
  s.processor = GetParam().processor;
  s.floats = GetParam().floats;
  const int M = 300;
  for (int m = 0; m < M; ++m) {
    s.labels.push_back("Subject01:M" + std::to_string(m));
    s.descriptions.push_back("marker number " + std::to_string(m));
  }
  for (int f = 0; f < 4; ++f) {
    std::vector<Eigen::Vector3d> row;
    for (int m = 0; m < M; ++m) row.push_back({double(m), double(f), -double(m)});
    s.points.push_back(row);
  }
  for (bool understated : {false, true}) {
    if (understated) s.parameter_blocks = 1;
    const std::string path = write("many.c3d", s);
    const CaptureInfo info = read_c3d_info(path);
    ASSERT_EQ(info.points.size(), 300u) << understated;
    EXPECT_EQ(info.points[299], "Subject01:M299");
    EXPECT_EQ(info.points[255], "Subject01:M255");
    EXPECT_EQ(info.descriptions[299], "marker number 299");
    EXPECT_EQ(info.frames, 4);
    EXPECT_TRUE(info.warnings.empty()) << all_warnings(info);
    const CaptureTrack t = read_c3d_track(path, {"Subject01:M298"});
    EXPECT_DOUBLE_EQ(t.position(3, 0), test::c3d_stored(s, 298.0));
    EXPECT_DOUBLE_EQ(t.position(3, 1), 3.0);
  }
}

// Blank slots and repeated labels: blanks become "pointN", the second of a label gets "_2".
TEST_P(C3dVendorVariants, BlankAndRepeatedLabelsAreRenamedAndSaidSo) {
  test::C3dSpec s = spec(GetParam(), 6);
  s.labels = {"RWRI", "", "RWRI", "*12", "point2"};
  for (int f = 0; f < 6; ++f) {
    s.points[f] = {{1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}, {5, 5, 5}};
    s.valid[f] = {true, true, true, true, true};
  }
  const std::string path = write("labels.c3d", s);
  const CaptureInfo info = read_c3d_info(path);
  EXPECT_EQ(info.points, (std::vector<std::string>{"RWRI", "point2_2", "RWRI_2", "*12", "point2"}));
  EXPECT_EQ(info.label_notes[0], "");
  EXPECT_EQ(info.label_notes[1], "blank label in the file");
  EXPECT_EQ(info.label_notes[2], "a repeat of 'RWRI' in the file, renamed");
  EXPECT_EQ(info.label_notes[3], "");
  EXPECT_DOUBLE_EQ(read_c3d_track(path, {"RWRI_2"}).position(0, 0), 3.0);
  // Vicon's unlabelled "*12" is a label, not a pattern, when it matches exactly.
  EXPECT_DOUBLE_EQ(read_c3d_track(path, {"*12"}).position(0, 0), 4.0);
}

// Negative residual: invalid; a zero point with a zero residual: not seen; a point at the
// origin with a residual is a real sample.
TEST_P(C3dVendorVariants, ZeroPointWithZeroResidualIsNotSeen) {
  test::C3dSpec s = spec(GetParam(), 20);
  s.invalid_as_zero = true;
  s.points[3][0] = Eigen::Vector3d::Zero();
  const std::string path = write("zero.c3d", s);
  const CaptureTrack b = read_c3d_track(path, {"B"});
  for (int f = 0; f < 20; ++f) EXPECT_EQ(b.valid[f], f < 5 || f > 7) << f;
  const CaptureTrack a = read_c3d_track(path, {"A"});
  EXPECT_TRUE(a.valid[3]);
  EXPECT_EQ(a.position.row(3).norm(), 0.0);
  const CaptureInfo info = read_c3d_info(path);
  EXPECT_DOUBLE_EQ(info.valid_fraction[0], 1.0);
  EXPECT_DOUBLE_EQ(info.valid_fraction[1], 17.0 / 20.0);
}

// The Optotrak export as it is: 54 points, the header (frames 1..1149) and POINT:FRAMES both
// claim 1149 frames, the file holds 29. The whole frames present are read, as ezc3d does,
// with one warning.
TEST_P(C3dVendorVariants, CountsThatAgreeOnMoreThanTheFileHoldsReadTheWholeFrames) {
  test::C3dSpec s;
  s.processor = GetParam().processor;
  s.floats = GetParam().floats;
  s.rate = 100.0f;
  for (int m = 0; m < 54; ++m) s.labels.push_back("Marker_" + std::to_string(m + 1));
  for (int f = 0; f < 29; ++f) {
    std::vector<Eigen::Vector3d> row;
    for (int m = 0; m < 54; ++m) row.push_back({10.0 * m + f, -2.0 * f, 1000.0 + m});
    s.points.push_back(row);
  }
  s.header_last = 1149;
  s.frames = 1149;
  const std::string path = write("optotrak.c3d", s);
  const std::string bytes = test::c3d_bytes(s);
  const CaptureInfo info = read_c3d_info(path);
  EXPECT_EQ(info.frames, 29);
  EXPECT_EQ(info.warnings, std::vector<std::string>{
                               "header and POINT:FRAMES claim 1149 frames, the file holds 29"});
  const CaptureTrack t = read_c3d_track(path, {"Marker_54"});
  EXPECT_EQ(t.warnings, info.warnings);
  ASSERT_EQ(t.position.rows(), 29);
  for (int f = 0; f < 29; ++f) {
    ASSERT_TRUE(t.valid[f]) << f;
    EXPECT_NEAR(t.position(f, 0), test::c3d_stored(s, 530.0 + f), 1e-9) << f;
    EXPECT_NEAR(t.position(f, 1), test::c3d_stored(s, -2.0 * f), 1e-9) << f;
  }
  EXPECT_NEAR(t.t[28], 0.28, 1e-9);

  // Cut inside frame 29: the 28 whole ones, and how much of the cut one there was.
  const size_t frame = 54 * 4 * (s.floats ? 4 : 2);
  const std::string cut_path = test::temp_path("optotrak_cut.c3d");
  const size_t data = (static_cast<size_t>(data_block(bytes, s.processor)) - 1) * 512;
  std::ofstream(cut_path, std::ios::binary) << bytes.substr(0, data + 28 * frame + frame / 2);
  const CaptureInfo cut = read_c3d_info(cut_path);
  EXPECT_EQ(cut.frames, 28);
  EXPECT_EQ(cut.warnings,
            std::vector<std::string>{"header and POINT:FRAMES claim 1149 frames, the "
                                     "file holds 28 (and " +
                                     std::to_string(frame / 2) + " bytes of a cut frame)"});

  // The header alone, overstating: nothing says otherwise, and the frames present are read.
  test::C3dSpec header_only = spec(GetParam(), 20);
  header_only.header_last = 1149;
  header_only.frames_type = test::C3dSpec::FramesParameter::kNone;
  const CaptureInfo h = read_c3d_info(write("header_only.c3d", header_only));
  EXPECT_EQ(h.frames, 20);
  EXPECT_EQ(h.warnings, std::vector<std::string>{"header claims 1149 frames, the file holds 20"});

  // No whole frame: refused, naming the counts.
  const std::string none_path = test::temp_path("optotrak_none.c3d");
  std::ofstream(none_path, std::ios::binary) << bytes.substr(0, data + frame - 1);
  const std::string e = error_of(none_path);
  EXPECT_NE(e.find("byte " + std::to_string(data) + ": truncated point data: no whole frame of " +
                   std::to_string(frame) + " bytes"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("the header (frames 1..1149) says 1149, POINT:FRAMES says 1149"),
            std::string::npos)
      << e;
}

INSTANTIATE_TEST_SUITE_P(IntelDecSgi, C3dVendorVariants,
                         ::testing::Values(Variant{84, true}, Variant{84, false}, Variant{85, true},
                                           Variant{85, false}, Variant{86, true},
                                           Variant{86, false}),
                         name_of);

TEST(C3dVendorVariants, ManufacturerAndPointUsedThatDisagrees) {
  test::C3dSpec s = spec({86, false}, 10);
  s.company = "Vicon";
  s.software = "Nexus 2.12";
  s.used = 7;
  const CaptureInfo info = read_c3d_info(write("maker.c3d", s));
  EXPECT_EQ(info.manufacturer, "Vicon, Nexus 2.12");
  EXPECT_NE(all_warnings(info).find("POINT:USED 7 disagrees with the header's 3 points"),
            std::string::npos)
      << all_warnings(info);
  EXPECT_EQ(info.frames, 10);
}

TEST(C3dVendorVariants, MeanOfEveryMarkerAPatternMatches) {
  test::C3dSpec s = spec({84, true}, 20);
  s.labels = {"Subject01:RWRA", "Subject01:LELB", "Subject01:RWRB"};
  const std::string path = write("pattern.c3d", s);
  const CaptureTrack t = read_c3d_track(path, {"Subject01:*WR*"});
  EXPECT_EQ(t.points, (std::vector<std::string>{"Subject01:RWRA", "Subject01:RWRB"}));
  for (int f = 0; f < 20; ++f) {
    ASSERT_TRUE(t.valid[f]);
    EXPECT_NEAR(
        t.position(f, 0),
        0.5 * (test::c3d_stored(s, s.points[f][0][0]) + test::c3d_stored(s, s.points[f][2][0])),
        1e-9);
  }
  try {
    read_c3d_track(path, {"Subject01:*WRIST*"});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": no marker matches 'Subject01:*WRIST*' (nearest: "
                                                "Subject01:RWRA, Subject01:RWRB; the file has: "),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace isoemp
