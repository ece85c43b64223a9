// isoemp check, isoemp run --dynamics and the limits verdict end to end.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace {

const std::string kLetter = isoemp::test::asset("scenes/letter_a_planar3r.json");

// A scene on the planar arm with its demonstration, extra top-level keys and URDF text.
std::string planar_scene(const std::string& name, const std::string& extra,
                         const std::string& urdf = "") {
  std::string robot = isoemp::test::asset("robots/planar3r.urdf");
  if (!urdf.empty()) robot = isoemp::test::write_temp_file(name + ".urdf", urdf);
  return isoemp::test::write_temp_file(
      name + ".json", "{\"robot\": {\"urdf\": \"" + robot +
                          "\"}, \"demonstration\": {\"file\": \"" +
                          isoemp::test::asset("demos/letter_a.csv") +
                          "\"}, \"optimizer\": {\"updates\": 1, \"rollouts\": 4}" + extra + "}");
}

TEST(CheckCommand, ReplaysAResultAndWritesDynamicsCsv) {
  const std::string out = isoemp::test::temp_path("check_result");
  std::filesystem::remove_all(out);
  std::string err, text;
  // The letter with its limits on (the shipped scene turns them off).
  const std::string scene = planar_scene("check_letter", "");
  ASSERT_EQ(isoemp::test::run_isoemp(
                "run " + scene + " --updates 2 --rollouts 4 --quiet --out " + out, &err),
            0)
      << err;
  // The verdict and the limits column.
  const auto summary = nlohmann::json::parse(isoemp::test::read_text_file(out + "/summary.json"));
  ASSERT_TRUE(summary["limits"].is_object()) << summary.dump();
  for (const char* key : {"velocity_ratio", "acceleration_ratio", "torque_ratio"})
    EXPECT_EQ(summary["limits"][key].size(), 3u) << key;
  EXPECT_TRUE(summary["limits"]["executable"].is_boolean());
  EXPECT_TRUE(summary["final"].contains("limits"));
  const std::string costs = isoemp::test::read_text_file(out + "/costs.csv");
  EXPECT_EQ(costs.substr(0, costs.find('\n')),
            "update,total,ik,dissimilarity,collision,via_point,joint_acceleration,limits,seconds");

  ASSERT_EQ(isoemp::test::run_isoemp("check " + out, &err, &text), 0) << err;
  EXPECT_NE(text.find("dynamics: mean/max end-effector tracking error"), std::string::npos) << text;
  EXPECT_NE(text.find("saturated steps"), std::string::npos) << text;
  const std::string csv = isoemp::test::read_text_file(out + "/dynamics.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,q_sim_joint_1,q_sim_joint_2,q_sim_joint_3,tau_joint_1,tau_joint_2,tau_joint_3,x,y,"
            "z,distance");
  // The delivered samples (summary.json samples, dt) at 1 kHz and at 100 Hz.
  const auto delivered = nlohmann::json::parse(isoemp::test::read_text_file(out + "/summary.json"));
  const double duration = (delivered["samples"].get<int>() - 1) * delivered["dt"].get<double>();
  EXPECT_NEAR(std::count(csv.begin(), csv.end(), '\n'), 1 + duration * 1000.0, 2.0);
  const std::string other = isoemp::test::temp_path("check_100hz.csv");
  ASSERT_EQ(isoemp::test::run_isoemp("check " + out + " --rate 100 --out " + other, &err), 0)
      << err;
  const std::string slow = isoemp::test::read_text_file(other);
  EXPECT_NEAR(std::count(slow.begin(), slow.end(), '\n'), 1 + duration * 100.0, 2.0);

  // run --dynamics does the same after the run.
  const std::string again = isoemp::test::temp_path("check_run_dynamics");
  ASSERT_EQ(isoemp::test::run_isoemp("run " + kLetter + " --updates 1 --rollouts 4 --quiet " +
                                         "--dynamics --out " + again,
                                     &err, &text),
            0)
      << err;
  EXPECT_NE(text.find("dynamics: mean/max"), std::string::npos) << text;
  EXPECT_TRUE(std::filesystem::exists(again + "/dynamics.csv"));
}

TEST(CheckCommand, BadInputIsOneLineNamingTheFieldAndStatus2) {
  std::string err;
  // A folder without joints.csv.
  const std::string empty = isoemp::test::temp_path("check_empty");
  std::filesystem::create_directories(empty);
  EXPECT_EQ(isoemp::test::run_isoemp("check " + empty, &err), 2);
  EXPECT_NE(err.find("joints.csv: missing"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  // A negative acceleration.
  EXPECT_EQ(isoemp::test::run_isoemp(
                "run " + planar_scene("neg_acc", ", \"limits\": {\"acceleration\": -2}"), &err),
            2);
  EXPECT_NE(err.find("limits.acceleration: expected"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  // An effort of 0.
  const std::string joint =
      "<joint name=\"j\" type=\"revolute\"><parent link=\"b\"/><child link=\"l\"/>"
      "<origin xyz=\"0 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" velocity=\"2\" ";
  const std::string tail =
      "<joint name=\"tip\" type=\"fixed\"><parent link=\"l\"/><child link=\"t\"/>"
      "<origin xyz=\"1 0 0\"/></joint><link name=\"t\"/></robot>";
  const std::string inertial =
      "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" "
      "iyz=\"0\" izz=\"0.01\"/></inertial>";
  const std::string zero_effort = "<robot name=\"r\"><link name=\"b\"/><link name=\"l\">" +
                                  inertial + "</link>" + joint + "effort=\"0\"/></joint>" + tail;
  EXPECT_EQ(isoemp::test::run_isoemp("run " + planar_scene("zero_effort", "", zero_effort), &err),
            2);
  EXPECT_NE(err.find("joint 'j': <limit effort>: expected > 0"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  // No inertials when dynamics are asked for: refused before the run.
  const std::string bare = "<robot name=\"r\"><link name=\"b\"/><link name=\"l\"/>" + joint +
                           "effort=\"5\"/></joint>" + tail;
  EXPECT_EQ(isoemp::test::run_isoemp("run " + planar_scene("bare", "", bare) + " --quiet " +
                                         "--dynamics --out " + isoemp::test::temp_path("bare_out"),
                                     &err),
            2);
  EXPECT_NE(err.find("joint 'j' moves no link with an <inertial>"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST(RunCommand, WarnsOnceWhenTheResultExceedsTheLimits) {
  // A hundredth of the URDF speeds on the demonstration's own clock ("fixed": the timing
  // would slow it until it keeps them): no letter can be written that slowly in 2 s.
  std::string err;
  const std::string out = isoemp::test::temp_path("warn_out");
  ASSERT_EQ(isoemp::test::run_isoemp("run " +
                                         planar_scene("slow_limits",
                                                      ", \"limits\": {\"velocity_scale\": 0.01}, "
                                                      "\"timing\": {\"mode\": \"fixed\"}") +
                                         " --quiet --out " + out,
                                     &err),
            0)
      << err;
  EXPECT_NE(err.find("warning: the result exceeds limits: joint_"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  const auto summary = nlohmann::json::parse(isoemp::test::read_text_file(out + "/summary.json"));
  EXPECT_FALSE(summary["limits"]["executable"].get<bool>());
  EXPECT_GT(summary["limits"]["velocity_ratio"][0].get<double>() +
                summary["limits"]["velocity_ratio"][1].get<double>(),
            2.0);
}

}  // namespace
