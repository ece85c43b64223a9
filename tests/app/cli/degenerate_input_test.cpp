// Inputs at the edge of what makes sense: they either run to finite results or are refused
// with one line; NaN or inf never reaches a result file.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using isoemp::test::asset;
using isoemp::test::read_text_file;

// A scene on the planar arm around the demonstration in `csv`, with `basis` functions.
std::string write_scene(const std::string& name, const std::string& csv, int basis,
                        const json& location = {0.9, 0.3, 0.0}) {
  const std::string demo = isoemp::test::write_temp_file(name + ".csv", csv);
  json s = {
      {"name", name},
      {"robot", {{"urdf", asset("robots/planar3r.urdf")}}},
      {"demonstration", {{"file", demo}}},
      {"location", {{"xyz", location}, {"sigma", {0.02, 0.02, 0, 0, 0, 0.02}}, {"locked", {"z"}}}},
      {"shape", {{"basis", basis}, {"sigma", 0.01}}},
      {"ik", {{"max_iterations", 30}, {"tolerance", 1e-4}}},
      {"weights", {{"w", 100}, {"v1", 1}, {"v2", 1000}, {"v3", 0}}},
      {"obstacles", {{{"type", "sphere"}, {"center", {0.8, 0.3, 0.0}}, {"radius", 0.05}}}},
      {"optimizer", {{"rollouts", 6}, {"updates", 3}, {"seed", 1}}}};
  return isoemp::test::write_temp_file(name + ".json", s.dump());
}

// Runs the scene and checks every number in every result file is finite.
void expect_finite_results(const std::string& scene, const std::string& name) {
  const std::string out = isoemp::test::temp_path(name + "_out");
  fs::remove_all(out);
  std::string err;
  ASSERT_EQ(isoemp::test::run_isoemp("run " + scene + " --quiet --out " + out, &err), 0) << err;
  for (const char* file : {"joints.csv", "trajectory.csv", "costs.csv"}) {
    std::istringstream text(read_text_file(out + "/" + file));
    std::string line;
    std::getline(text, line);  // header
    int rows = 0;
    for (; std::getline(text, line); ++rows) {
      std::istringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');) {
        char* end = nullptr;
        const double v = std::strtod(cell.c_str(), &end);
        if (end == cell.c_str()) continue;  // a label (e.g. the closest link)
        EXPECT_TRUE(std::isfinite(v)) << file << ": " << line;
      }
    }
    EXPECT_GT(rows, 0) << file;
  }
  const std::string summary = read_text_file(out + "/summary.json");
  EXPECT_EQ(summary.find("null"), std::string::npos) << summary;  // how nlohmann writes NaN
  const json j = json::parse(summary);
  EXPECT_TRUE(std::isfinite(j["final"]["total"].get<double>()));
}

std::string line_demo(int samples, double length) {
  std::string csv = "t,x,y,z\n";
  for (int i = 0; i < samples; ++i) {
    const double s = samples > 1 ? static_cast<double>(i) / (samples - 1) : 0.0;
    csv += std::to_string(0.01 * i) + "," + std::to_string(length * s) + ",0,0\n";
  }
  return csv;
}

TEST(DegenerateInput, TwoSamplesAndTwoBasisFunctionsRun) {
  expect_finite_results(write_scene("degenerate_t2", line_demo(2, 0.1), 2), "degenerate_t2");
}

TEST(DegenerateInput, MoreBasisFunctionsThanSamplesIsRefused) {
  std::string err;
  EXPECT_EQ(
      isoemp::test::run_isoemp("run " + write_scene("degenerate_n3", line_demo(2, 0.1), 3) +
                                   " --quiet --out " + isoemp::test::temp_path("degenerate_n3_out"),
                               &err),
      2);
  EXPECT_NE(err.find("shape.basis: expected at most 2 basis functions"), std::string::npos) << err;
}

TEST(DegenerateInput, CoincidentSamplesRun) {
  // The demonstration stands still: every sample at the same point.
  expect_finite_results(write_scene("degenerate_still", line_demo(50, 0.0), 10),
                        "degenerate_still");
}

TEST(DegenerateInput, ZeroLengthDemonstrationIsRefused) {
  // Every sample at the same time: no duration, no velocities.
  std::string csv = "t,x,y,z\n";
  for (int i = 0; i < 10; ++i) csv += "0," + std::to_string(0.01 * i) + ",0,0\n";
  std::string err;
  EXPECT_EQ(
      isoemp::test::run_isoemp("run " + write_scene("degenerate_zero", csv, 2) + " --quiet --out " +
                                   isoemp::test::temp_path("degenerate_zero_out"),
                               &err),
      2);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(err.find("internal error"), std::string::npos) << err;
}

TEST(DegenerateInput, CoordinatesOfAMillionMetresStayFinite) {
  // Far out of reach: the IK residual is huge, but every number stays finite.
  std::string csv = "t,x,y,z\n";
  for (int i = 0; i < 40; ++i) {
    csv += std::to_string(0.01 * i) + "," + std::to_string(1e6 + 0.01 * i) + ",-1e6,1e6\n";
  }
  expect_finite_results(write_scene("degenerate_far", csv, 5, {1e6, -1e6, 0.0}), "degenerate_far");
}

}  // namespace
