// isoemp export end to end: formats, resampling, bad input.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace {

std::vector<std::vector<double>> read_csv(const std::string& text, std::string* header) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(ExportCommand, CsvInRadiansAndDegreesAndResampled) {
  const std::string out = isoemp::test::temp_path("export_letter");
  std::filesystem::remove_all(out);
  std::string err, text;
  ASSERT_EQ(isoemp::test::run_isoemp("run " + isoemp::test::asset("scenes/letter_a_planar3r.json") +
                                         " --updates 1 --rollouts 4 --quiet --out " + out,
                                     &err),
            0)
      << err;
  EXPECT_TRUE(std::filesystem::exists(out + "/joint_trajectory.yaml"));
  std::string h1, h2, h3;
  const auto joints = read_csv(isoemp::test::read_text_file(out + "/joints.csv"), &h1);
  ASSERT_EQ(isoemp::test::run_isoemp("export " + out + " --format csv-rad", &err, &text), 0) << err;
  EXPECT_NE(text.find("export: 240 samples at 120 Hz; " + out + "/joints_rad.csv"),
            std::string::npos)
      << text;
  const auto rad = read_csv(isoemp::test::read_text_file(out + "/joints_rad.csv"), &h2);
  EXPECT_EQ(h2, h1);
  EXPECT_EQ(rad, joints);
  const std::string deg_file = isoemp::test::temp_path("export_deg.csv");
  ASSERT_EQ(isoemp::test::run_isoemp(
                "export " + out + " --format csv-deg --rate 1000 --out " + deg_file, &err, &text),
            0)
      << err;
  const auto deg = read_csv(isoemp::test::read_text_file(deg_file), &h3);
  EXPECT_EQ(h3, "t,joint_1,joint_2,joint_3");
  ASSERT_GT(deg.size(), 1900u);
  EXPECT_NEAR(deg[1][0], 0.001, 1e-12);
  for (int j = 1; j <= 3; ++j) {
    EXPECT_NEAR(deg.front()[j], joints.front()[j] * 180.0 / M_PI, 1e-9);
    EXPECT_NEAR(deg.back()[j], joints.back()[j] * 180.0 / M_PI, 1e-9);
  }
  // Every 1000 Hz sample that falls on a 120 Hz one (each 25 ms) is that sample (the scene's
  // step is 1/120 s to 7 digits, so the ticks drift by up to 2 us over the path).
  for (size_t k = 0; k < deg.size(); k += 25)
    EXPECT_NEAR(deg[k][1], joints[k * 3 / 25][1] * 180.0 / M_PI, 1e-4) << k;
}

TEST(ExportCommand, BadInputIsOneLineAndStatus2) {
  const std::string empty = isoemp::test::temp_path("export_empty");
  std::filesystem::create_directories(empty);
  struct Case {
    std::string args, message;
  } cases[] = {
      {"export " + empty, "joints.csv: missing"},
      {"export " + empty + "/nothing", "not a results folder"},
      {"export " + empty + " --format ros-json", "--format: expected ros-yaml, csv-rad or csv-deg"},
      {"export " + empty + " --rate x", "--rate"},
  };
  for (const Case& c : cases) {
    std::string err;
    EXPECT_EQ(isoemp::test::run_isoemp(c.args, &err), 2) << c.args;
    EXPECT_NE(err.find(c.message), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
}

}  // namespace
