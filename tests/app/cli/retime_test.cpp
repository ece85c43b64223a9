// The delivered timing end to end: isoemp run's timing block on the main job, isoemp retime of
// a results folder and of a joint CSV, its bad input, and the Bullet replay at the new speed.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace {

using isoemp::test::read_text_file;
using isoemp::test::run_isoemp;
using json = nlohmann::json;

// The README's main job, once for every test here: under ctest once for all of them
// (Timing.MainJobResults writes the folder $ISOEMP_MAIN_JOB_RESULTS names); a test run
// alone runs it itself. The tests only read that folder.
const std::string& main_job() {
  static const std::string out = [] {
    const char* shared = std::getenv("ISOEMP_MAIN_JOB_RESULTS");
    if (shared && std::filesystem::exists(std::string(shared) + "/summary.json"))
      return std::string(shared);
    const std::string dir = isoemp::test::temp_path("retime_main_job");
    std::filesystem::remove_all(dir);
    std::string err;
    EXPECT_EQ(run_isoemp("run " + isoemp::test::asset("scenes/golf_lwr4.json") +
                             " --quiet --threads 2 --out " + dir,
                         &err),
              0)
        << err;
    return dir;
  }();
  return out;
}

int rows(const std::string& csv) {
  const std::string text = read_text_file(csv);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n')) - 1;
}

TEST(Timing, TheMainJobIsAnExecutableSwingOfAtMost4p5Seconds) {
  const json s = json::parse(read_text_file(main_job() + "/summary.json"));
  const json& t = s["timing"];
  EXPECT_EQ(t["mode"], "follow");
  EXPECT_LE(t["duration_s"].get<double>(), 4.5);  // the uniform slow-down handed back 24 s
  EXPECT_GE(t["duration_s"].get<double>(), t["demonstrated_duration_s"].get<double>());
  EXPECT_NEAR(t["slowdown"].get<double>(),
              t["duration_s"].get<double>() / t["demonstrated_duration_s"].get<double>(), 1e-12);
  EXPECT_FALSE(t.contains("infeasible"));
  EXPECT_TRUE(s["limits"]["executable"].get<bool>()) << s["limits"].dump();
  EXPECT_LE(s["mean_ik_error_m"].get<double>(), 1e-3);
  EXPECT_EQ(t["binding"].size(), 8u);  // seven joints and the pace
  // joints.csv holds the delivered samples, path.csv the search's.
  EXPECT_EQ(rows(main_job() + "/joints.csv"), s["samples"].get<int>());
  EXPECT_EQ(rows(main_job() + "/path.csv"), s["path_samples"].get<int>());
  EXPECT_NEAR(s["samples"].get<int>() * s["dt"].get<double>(),
              t["duration_s"].get<double>() + s["dt"].get<double>(), s["dt"].get<double>());
}

TEST(Timing, TheMainJobUnderAJerkLimitKeepsItAndStaysNearItsOptimum) {
  // The main job's path retimed with "limits": {"jerk": 100} (isoemp retime --jerk).
  const std::string dir = isoemp::test::temp_path("retime_jerk");
  std::filesystem::remove_all(dir);
  std::string err;
  ASSERT_EQ(run_isoemp("retime " + main_job() + " --jerk 100 --out " + dir, &err), 0) << err;
  const json s = json::parse(read_text_file(dir + "/summary.json"));
  ASSERT_TRUE(s["limits"].contains("jerk_ratio")) << s["limits"].dump();
  for (const json& ratio : s["limits"]["jerk_ratio"]) EXPECT_LE(ratio.get<double>(), 1.01);
  EXPECT_TRUE(s["limits"]["executable"].get<bool>()) << s["limits"].dump();
  // 4.66 s when written, against the main job's 4.33 s without the jerk limit (a smoothing
  // by a running minimum and mean took 14 s): pinned within 10 % of it.
  const json free = json::parse(read_text_file(main_job() + "/summary.json"));
  EXPECT_LE(s["timing"]["duration_s"].get<double>(),
            1.10 * free["timing"]["duration_s"].get<double>());
  // time_optimal_s is that optimum without the jerk limit.
  EXPECT_NEAR(s["timing"]["time_optimal_s"].get<double>(),
              free["timing"]["duration_s"].get<double>(), 0.01);
}

TEST(Timing, BulletTracksTheDeliveredSwingWithin1Centimetre) {
  std::string err, out;
  ASSERT_EQ(run_isoemp("check " + main_job() + " --out " + isoemp::test::temp_path("dynamics.csv"),
                       &err, &out),
            0)
      << err;
  const size_t at = out.find("tracking error ");
  ASSERT_NE(at, std::string::npos) << out;
  const double max_error = std::stod(out.substr(out.find('/', at) + 1));
  EXPECT_LE(max_error, 0.01) << out;
}

TEST(Timing, RetimeAResultsFolderFastestIsNoSlowerThanFollow) {
  const std::string out = isoemp::test::temp_path("retime_fastest");
  std::filesystem::remove_all(out);
  std::string err, text;
  ASSERT_EQ(
      run_isoemp("retime " + main_job() + " --mode fastest --grid 800 --out " + out, &err, &text),
      0)
      << err;
  EXPECT_NE(text.find("timing fastest"), std::string::npos) << text;
  const json follow = json::parse(read_text_file(main_job() + "/summary.json"));
  const json fastest = json::parse(read_text_file(out + "/summary.json"));
  EXPECT_EQ(fastest["timing"]["mode"], "fastest");
  EXPECT_EQ(fastest["timing"]["grid"], 800);
  EXPECT_LE(fastest["timing"]["duration_s"].get<double>(),
            follow["timing"]["duration_s"].get<double>() + 1e-9);
  EXPECT_TRUE(fastest["limits"]["executable"].get<bool>());
  EXPECT_EQ(fastest["result"], follow["result"]);  // the same path, timed anew
  EXPECT_EQ(rows(out + "/joints.csv"), fastest["samples"].get<int>());
  EXPECT_EQ(read_text_file(out + "/costs.csv"), read_text_file(main_job() + "/costs.csv"));
  EXPECT_EQ(json::parse(read_text_file(out + "/scene.json"))["timing"]["mode"], "fastest");
}

TEST(Timing, RetimeAJointCsvFromAnywhere) {
  const std::string csv = isoemp::test::write_temp_file(
      "retime_joints.csv",
      "t,joint_1,joint_2,joint_3\n0,0,0,0\n0.1,0.2,0.1,0\n0.2,0.6,0.2,0.1\n0.3,1,0.3,0.1\n");
  const std::string out = isoemp::test::temp_path("retime_joints_out.csv");
  std::string err, text;
  ASSERT_EQ(run_isoemp("retime --joints " + csv + " --urdf " +
                           isoemp::test::asset("robots/planar3r.urdf") + " --mode fastest " +
                           "--rate 100 --out " + out,
                       &err, &text),
            0)
      << err;
  EXPECT_NE(text.find("timing fastest"), std::string::npos) << text;
  const std::string written = read_text_file(out);
  EXPECT_EQ(written.substr(0, written.find('\n')), "t,joint_1,joint_2,joint_3");
  EXPECT_GT(rows(out), 3);
}

TEST(Timing, RetimeBadInputIsOneLineAndStatus2) {
  const std::string urdf = isoemp::test::asset("robots/planar3r.urdf");
  const auto refused = [&](const std::string& name, const std::string& text,
                           const std::string& expected, const std::string& extra = "") {
    const std::string csv = isoemp::test::write_temp_file(name, text);
    std::string err;
    EXPECT_EQ(run_isoemp("retime --joints " + csv + " --urdf " + urdf + extra, &err), 2) << name;
    EXPECT_NE(err.find(expected), std::string::npos) << name << ": " << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  };
  refused("rt_order.csv", "t,joint_1,joint_2,joint_3\n0,0,0,0\n0.1,1,0,0\n0.1,2,0,0\n",
          "rt_order.csv:4: t: expected a time after the previous");
  refused("rt_column.csv", "t,joint_1,elbow,joint_3\n0,0,0,0\n",
          "rt_column.csv:1: column 'elbow': not a joint of the chain");
  refused("rt_nan.csv", "t,joint_1,joint_2,joint_3\n0,0,0,0\n0.1,nan,0,0\n",
          "rt_nan.csv:3: joint_1: 'nan' is not finite");
  refused("rt_zero.csv", "t,joint_1,joint_2,joint_3\n0,0,0,0\n0.1,1,0,0\n",
          "--acceleration: expected", " --acceleration 0");
  refused("rt_missing.csv", "t,joint_1,joint_3\n0,0,0\n0.1,1,0\n",
          "rt_missing.csv:1: no column for joint 'joint_2'");
}

}  // namespace
