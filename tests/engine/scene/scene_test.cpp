#include "scene/scene.h"

#include <cmath>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"
#include "scene/problem_builder.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

TEST(Scene, ShippedScenesLoadAndBuild) {
  for (const char* name :
       {"letter_a_planar3r", "golf_lwr4", "golf_irb140", "golf_scara", "golf_lwr4_arm"}) {
    const Scene scene = load_scene(test::asset(std::string("scenes/") + name + ".json"));
    EXPECT_EQ(scene.name, name);
    const auto problem = build_problem(scene);
    EXPECT_GT(problem->X_H.rows(), 100) << name;
    EXPECT_EQ(problem->theta0.theta_S.rows(), scene.shape.basis);
  }
}

TEST(Scene, JsonRoundTripKeepsEveryInput) {
  const Scene a = load_scene(test::asset("scenes/golf_lwr4.json"));
  const std::string text = scene_to_json(a);
  const std::string path = test::temp_path("roundtrip.json");  // paths are not opened
  std::ofstream(path) << text;
  const Scene b = load_scene(path);
  std::remove(path.c_str());
  EXPECT_EQ(scene_to_json(b), text);
  EXPECT_EQ(b.obstacles.size(), a.obstacles.size());
  EXPECT_EQ(b.via_points.size(), a.via_points.size());
}

TEST(Scene, ASpeedViaPointGetsLocalShapeNoiseAtItsTime) {
  Scene scene = load_scene(test::asset("scenes/golf_lwr4.json"));
  ASSERT_FALSE(scene.via_points.empty());
  scene.via_points[0].speed.reset();
  EXPECT_TRUE(build_problem(scene)->exploration.local.empty());
  scene.via_points[0].speed = 3.0;
  const auto problem = build_problem(scene);
  ASSERT_EQ(problem->exploration.local.size(), 1u);
  const double duration = problem->dt * (problem->X_H.rows() - 1);
  EXPECT_NEAR(problem->exploration.local[0].at,
              scene.via_points[0].time * scene.demonstration.time_scale / duration, 0.01);
  EXPECT_EQ(problem->exploration.local[0].sigma, scene.shape.speed_sigma);
  scene.shape.speed_sigma = 0.0;
  EXPECT_TRUE(build_problem(scene)->exploration.local.empty());
}

struct BadScene {
  std::string json;
  std::string message;
};

void PrintTo(const BadScene& c, std::ostream* os) { *os << c.message; }

class SceneErrors : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneErrors, NameTheJsonPathAndWhatWasExpected) {
  const std::string path = test::write_temp_file("bad_scene.json", GetParam().json);
  try {
    load_scene(path);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(GetParam().message), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(what.rfind(path, 0), 0u) << what;  // starts with the file
  }
}

const std::string kBase = R"("robot": {"urdf": "r.urdf"}, "demonstration": {"file": "d.csv"})";

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneErrors,
    ::testing::Values(
        BadScene{"{", "not valid JSON"},
        // nlohmann refuses 1e999 while parsing; the message still names the field and line.
        BadScene{"{" + kBase + ",\n \"weights\": {\"w\": 1e999}}",
                 ":2:19: weights.w: expected a finite number"},
        BadScene{"{" + kBase + ", \"location\": {\"xyz\": [0, -1e400, 0]}}",
                 "location.xyz[1]: expected a finite number"},
        BadScene{"{" + kBase + ", \"obstacles\": [{}, {\"radius\": 1e999}]}",
                 "obstacles[1].radius: expected a finite number"},
        BadScene{"{\n  \"robot\": {\"urdf\": \"x\"},\n  \"demonstration\": {\"file\": 3}\n}",
                 "demonstration.file: expected a string, got 3"},
        BadScene{"{" + kBase + ", \"wieghts\": {}}", "wieghts: unknown key"},
        BadScene{"{" + kBase + ", \"weights\": {\"w\": -1}}",
                 "weights.w: expected a number >= 0, got -1"},
        BadScene{"{" + kBase + ", \"weights\": {\"w\": \"high\"}}", "weights.w: expected a number"},
        BadScene{"{" + kBase + ", \"location\": {\"sigma\": [1, 2]}}",
                 "location.sigma: expected an array of 6 numbers"},
        BadScene{"{" + kBase + ", \"location\": {\"locked\": [\"spin\"]}}",
                 "location.locked[0]: expected one of"},
        BadScene{"{" + kBase + ", \"shape\": {\"basis\": 2.5}}",
                 "shape.basis: expected an integer"},
        BadScene{"{" + kBase + ", \"ik\": {\"mode\": \"joint\"}}",
                 "ik.mode: expected \"position\" or \"pose\""},
        BadScene{"{" + kBase + ", \"obstacles\": [{\"type\": \"cone\"}]}",
                 "obstacles[0].type: expected"},
        BadScene{"{" + kBase + ", \"obstacles\": [{\"type\": \"sphere\", \"center\": [0, 0, 0]}]}",
                 "obstacles[0].radius: missing"},
        BadScene{"{" + kBase + ", \"via_points\": [{\"time\": 1}]}",
                 "via_points[0].position: missing"},
        BadScene{"{" + kBase + ", \"optimizer\": {\"rollouts\": 1}}",
                 "optimizer.rollouts: expected an integer in [2, 100000]"},
        BadScene{"{" + kBase + ", \"optimizer\": {\"method\": \"cma\"}}",
                 "optimizer.method: expected \"reps\", \"pi2\" or \"cma-es\""},
        BadScene{"{\"demonstration\": {\"file\": \"d.csv\"}}", "robot: missing"},
        BadScene{"{" + kBase + ", \"collision\": {\"mode\": \"links\"}}",
                 "collision.mode: expected \"path\""},
        BadScene{"{" + kBase + ", \"collision\": {\"link_shapes\": \"spheres\"}}",
                 "collision.link_shapes: expected"},
        BadScene{"{" + kBase + ", \"obstacles\": [{\"type\": \"plane\", \"normal\": [0, 0, 0]}]}",
                 "obstacles[0].normal: expected a non-zero vector"},
        BadScene{"{" + kBase + ", \"obstacles\": [{\"type\": \"mesh\"}]}",
                 "obstacles[0].file: missing"}));

TEST(Scene, ProblemBuilderChecksFilesAndCrossFieldRules) {
  const std::string robots = test::asset("robots/planar3r.urdf");
  const std::string demo = test::asset("demos/letter_a.csv");
  auto scene_with = [&](const std::string& extra) {
    return test::write_temp_file("cross.json", "{\"robot\": {\"urdf\": \"" + robots +
                                                   "\"}, \"demonstration\": {\"file\": \"" + demo +
                                                   "\"}" + extra + "}");
  };
  EXPECT_NO_THROW(build_problem(load_scene(scene_with(""))));
  EXPECT_THROW(build_problem(load_scene(scene_with(", \"ik\": {\"q0\": [0, 0]}"))), Error);
  EXPECT_THROW(build_problem(load_scene(scene_with(", \"shape\": {\"basis\": 1000}"))), Error);
  EXPECT_THROW(build_problem(load_scene(
                   scene_with(", \"via_points\": [{\"time\": 9, \"position\": [0,0,0]}]"))),
               Error);
  const std::string missing = test::write_temp_file(
      "missing.json",
      "{\"robot\": {\"urdf\": \"nope.urdf\"}, \"demonstration\": {\"file\": \"d.csv\"}}");
  try {
    build_problem(load_scene(missing));
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nope.urdf: cannot open URDF file"), std::string::npos)
        << e.what();
  }
}

TEST(Scene, ViaPointsByPhaseToleranceAndHandling) {
  const std::string robots = test::asset("robots/planar3r.urdf");
  const std::string demo = test::asset("demos/letter_a.csv");
  auto scene_with = [&](const std::string& vias, const std::string& extra = "") {
    return test::write_temp_file("via.json", "{\"robot\": {\"urdf\": \"" + robots +
                                                 "\"}, \"demonstration\": {\"file\": \"" + demo +
                                                 "\", \"time_scale\": 2}, \"via_points\": [" +
                                                 vias + "]" + extra + "}");
  };
  const Scene s = load_scene(
      scene_with("{\"phase\": 0.5, \"position\": [0,0,0], \"tolerance\": 0.002}, {\"time\": 1, "
                 "\"position\": [0,0,0]}"));
  ASSERT_EQ(s.via_points.size(), 2u);
  EXPECT_DOUBLE_EQ(*s.via_points[0].phase, 0.5);
  EXPECT_DOUBLE_EQ(s.via_points[0].tolerance, 0.002);
  EXPECT_FALSE(s.via_points[1].phase);
  EXPECT_DOUBLE_EQ(s.via_points[1].tolerance, 0.01);  // the default
  EXPECT_EQ(s.optimizer.via_points, ViaPointHandling::kConstrain);
  const auto p = build_problem(s);
  // A phase is a fraction of the capture's duration, on the search's (scaled) clock.
  const double duration = (p->X_H.rows() - 1) * p->dt;
  EXPECT_NEAR(p->cost.via_points()[0].time, 0.5 * duration, 1e-9);
  EXPECT_DOUBLE_EQ(p->cost.via_points()[1].time, 2.0);
  EXPECT_FALSE(p->via_projection.empty());
  // The round trip keeps phase, time and tolerance as written.
  const std::string path = test::temp_path("via_roundtrip.json");
  std::ofstream(path) << scene_to_json(s);
  const Scene back = load_scene(path);
  EXPECT_DOUBLE_EQ(*back.via_points[0].phase, 0.5);
  EXPECT_DOUBLE_EQ(back.via_points[1].time, 1.0);
  EXPECT_DOUBLE_EQ(back.via_points[0].tolerance, 0.002);
  // The paper's handling: the cost alone, no projection.
  const auto cost = build_problem(load_scene(scene_with(
      "{\"time\": 1, \"position\": [0,0,0]}", ", \"optimizer\": {\"via_points\": \"cost\"}")));
  EXPECT_TRUE(cost->via_projection.empty());

  const auto message = [&](const std::string& vias, const std::string& extra = "") {
    try {
      build_problem(load_scene(scene_with(vias, extra)));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
      message("{\"phase\": 1.5, \"position\": [0,0,0]}").find("via_points[0].phase: expected"),
      std::string::npos);
  EXPECT_NE(message("{\"phase\": 0.5, \"time\": 1, \"position\": [0,0,0]}")
                .find("via_points[0]: expected an object with either \"time\" or \"phase\""),
            std::string::npos);
  EXPECT_NE(message("{\"time\": 1, \"position\": [0,0,0], \"tolerance\": 0}")
                .find("via_points[0].tolerance: expected"),
            std::string::npos);
  EXPECT_NE(message("{\"time\": 1, \"position\": [0,0,0]}", ", \"optimizer\": {\"via_points\": 1}")
                .find("optimizer.via_points"),
            std::string::npos);
  // A time past the capture's end is still refused.
  EXPECT_NE(message("{\"time\": 99, \"position\": [0,0,0]}")
                .find("via_points[0].time: expected a time within"),
            std::string::npos);
}

TEST(Scene, DemonstrationOriginIsReadWrittenAndScaledAbout) {
  const std::string scene_path = test::asset("scenes/golf_lwr4.json");
  Scene scene = load_scene(scene_path);
  const auto plain = build_problem(scene);
  EXPECT_EQ(scene.demonstration.options.origin, "file");
  EXPECT_EQ(scene_to_json(scene).find("\"origin\""), std::string::npos);
  scene.demonstration.options.origin = "first";
  const auto first = build_problem(scene);
  // Scaled about the first sample: X_H = scale (P - P_0).
  EXPECT_DOUBLE_EQ(first->X_H.row(0).norm(), 0.0);
  for (int t : {10, 200}) {
    EXPECT_NEAR((first->X_H.row(t) - (plain->X_H.row(t) - plain->X_H.row(0))).norm(), 0.0, 1e-12);
  }
  const Scene back = parse_scene(scene_to_json(scene), scene_path);
  EXPECT_EQ(back.demonstration.options.origin, "first");
  // A bad value names the field; parse_scene names the label it is given.
  std::string json = scene_to_json(scene);
  json.replace(json.find("\"first\""), 7, "\"middle\"");
  try {
    parse_scene(json, scene_path, "batch.json: job 2");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("batch.json: job 2: demonstration.origin: expected "
                                         "\"file\", \"first\" or \"centroid\""),
              std::string::npos)
        << e.what();
  }
}

TEST(Scene, LimitsBlockAndTimeScale) {
  const std::string robots = test::asset("robots/planar3r.urdf");
  const std::string demo = test::asset("demos/letter_a.csv");
  auto scene_with = [&](const std::string& extra, const std::string& demo_extra = "") {
    return test::write_temp_file("limits.json", "{\"robot\": {\"urdf\": \"" + robots +
                                                    "\"}, \"demonstration\": {\"file\": \"" + demo +
                                                    "\"" + demo_extra + "}" + extra + "}");
  };
  const auto plain = build_problem(load_scene(scene_with("")));
  ASSERT_FALSE(plain->cost.joint_limits().empty());
  EXPECT_DOUBLE_EQ(plain->cost.joint_limits().velocity[0], 2.0);
  EXPECT_DOUBLE_EQ(plain->cost.joint_limits().acceleration[0], 10.0);  // 5 x velocity
  // The default "follow" timing keeps the limits: no v4 in the search unless the scene sets it;
  // "fixed" timing charges them with v4 = 100.
  EXPECT_DOUBLE_EQ(plain->cost.weights().v4, 0.0);
  Scene fixed = load_scene(scene_with(""));
  fixed.timing.mode = TimingMode::kFixed;
  EXPECT_DOUBLE_EQ(build_problem(fixed)->cost.weights().v4, 100.0);
  EXPECT_DOUBLE_EQ(plain->cost.charge_from(), 0.97);

  const Scene s =
      load_scene(scene_with(", \"limits\": {\"velocity_scale\": 0.5, \"acceleration\": [1, 2, 3], "
                            "\"effort_scale\": 2, \"charge_from\": 0.9}, \"weights\": {\"v4\": 7}",
                            ", \"time_scale\": 2"));
  const auto p = build_problem(s);
  EXPECT_DOUBLE_EQ(p->cost.joint_limits().velocity[1], 1.0);
  EXPECT_DOUBLE_EQ(p->cost.joint_limits().acceleration[2], 3.0);
  EXPECT_DOUBLE_EQ(p->cost.joint_limits().effort[0], 40.0);
  EXPECT_DOUBLE_EQ(p->cost.weights().v4, 7.0);
  EXPECT_DOUBLE_EQ(p->cost.charge_from(), 0.9);
  EXPECT_DOUBLE_EQ(p->dt, 2.0 * plain->dt);  // twice as slow
  EXPECT_EQ(p->X_H.rows(), plain->X_H.rows());
  // The round trip keeps the block.
  const std::string text = scene_to_json(s);
  EXPECT_NE(text.find("\"time_scale\": 2"), std::string::npos);
  EXPECT_NE(text.find("\"velocity_scale\": 0.5"), std::string::npos);
  EXPECT_NE(text.find("\"charge_from\": 0.9"), std::string::npos);
  EXPECT_TRUE(build_problem(load_scene(scene_with(", \"limits\": {\"enabled\": false}")))
                  ->cost.joint_limits()
                  .empty());

  // Via-points keep their phase: time x s, speed / s.
  const auto via = build_problem(load_scene(
      scene_with(", \"via_points\": [{\"time\": 1, \"position\": [0,0,0], \"speed\": 0.4}]",
                 ", \"time_scale\": 2")));
  EXPECT_DOUBLE_EQ(via->cost.via_points()[0].time, 2.0);
  EXPECT_DOUBLE_EQ(*via->cost.via_points()[0].speed, 0.2);

  const auto message = [&](const std::string& extra, const std::string& demo_extra = "") {
    try {
      build_problem(load_scene(scene_with(extra, demo_extra)));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(", \"limits\": {\"acceleration\": -1}").find("limits.acceleration: expected"),
            std::string::npos);
  EXPECT_NE(message(", \"limits\": {\"acceleration\": [1, -2, 3]}")
                .find("limits.acceleration[1]: expected a number > 0"),
            std::string::npos);
  EXPECT_NE(message(", \"limits\": {\"acceleration\": [1, 2]}")
                .find("limits.acceleration: expected one number or 3"),
            std::string::npos);
  EXPECT_NE(message(", \"limits\": {\"effort_scale\": 0}").find("limits.effort_scale: expected"),
            std::string::npos);
  EXPECT_NE(
      message(", \"limits\": {\"charge_from\": 1.5}").find("limits.charge_from: expected a number"),
      std::string::npos);
  EXPECT_NE(message(", \"limits\": {\"speed\": 1}").find("limits.speed: unknown key"),
            std::string::npos);
  EXPECT_NE(message("", ", \"time_scale\": 0").find("demonstration.time_scale: expected"),
            std::string::npos);
}

// A disabled block keeps its values, to be enabled later: each is checked as when enabled,
// with the same message.
TEST(Scene, ValuesInADisabledBlockAreCheckedAsWhenEnabled) {
  const std::string robots = test::asset("robots/planar3r.urdf");
  const std::string demo = test::asset("demos/letter_a.csv");
  const auto message = [&](const std::string& block) {
    try {
      build_problem(load_scene(
          test::write_temp_file("disabled.json", "{\"robot\": {\"urdf\": \"" + robots +
                                                     "\"}, \"demonstration\": {\"file\": \"" +
                                                     demo + "\"}, " + block + "}")));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Every value of "limits" that can be wrong, and what the refusal says.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"\"acceleration\": [1, 2]",
       "limits.acceleration: expected one number or 3 (one per joint), got 2"},
      {"\"acceleration\": [1, 2, 3, 4]",
       "limits.acceleration: expected one number or 3 (one per joint), got 4"},
      {"\"acceleration\": -1", "limits.acceleration: expected a number > 0"},
      {"\"acceleration\": []", "limits.acceleration: expected a number > 0"},
      {"\"acceleration\": [1, -2, 3]", "limits.acceleration[1]: expected a number > 0"},
      {"\"velocity_scale\": 0", "limits.velocity_scale: expected a number"},
      {"\"effort_scale\": -1", "limits.effort_scale: expected a number"},
      {"\"charge_from\": 1.5", "limits.charge_from: expected a number"},
      {"\"speed\": 1", "limits.speed: unknown key"},
  };
  for (const auto& [value, expected] : bad) {
    const std::string enabled = message("\"limits\": {" + value + "}");
    EXPECT_NE(enabled.find(expected), std::string::npos) << value << ": " << enabled;
    for (const char* flag : {"false", "true"}) {
      EXPECT_EQ(message("\"limits\": {\"enabled\": " + std::string(flag) + ", " + value + "}"),
                enabled)
          << value << ", enabled " << flag;
    }
  }
  // And a disabled block of good values is no limits at all.
  EXPECT_EQ(message("\"limits\": {\"enabled\": false, \"acceleration\": [1, 2, 3]}"), "no error");
}

TEST(Scene, SearchSettingsAreReadAndBadOnesNamed) {
  const std::string robots = test::asset("robots/planar3r.urdf");
  const std::string demo = test::asset("demos/letter_a.csv");
  auto scene_with = [&](const std::string& optimizer) {
    return test::write_temp_file("search.json", "{\"robot\": {\"urdf\": \"" + robots +
                                                    "\"}, \"demonstration\": {\"file\": \"" + demo +
                                                    "\"}, \"optimizer\": {" + optimizer + "}}");
  };
  const Scene s = load_scene(scene_with(
      "\"method\": \"cma-es\", \"deliver\": \"last\", \"decay\": 0.9, \"min_sigma_fraction\": "
      "0.2, \"covariance\": \"adapted\", \"covariance_rate\": 0.3, \"tolerance\": 0.01, "
      "\"patience\": 5"));
  EXPECT_EQ(s.optimizer.method, UpdaterMethod::kCmaes);
  EXPECT_EQ(s.optimizer.deliver, Delivery::kLast);
  EXPECT_EQ(s.optimizer.decay, 0.9);
  EXPECT_EQ(s.optimizer.min_sigma_fraction, 0.2);
  EXPECT_EQ(s.optimizer.covariance, CovarianceUpdate::kAdapted);
  EXPECT_EQ(s.optimizer.covariance_rate, 0.3);
  EXPECT_EQ(s.optimizer.tolerance, 0.01);
  EXPECT_EQ(s.optimizer.patience, 5);
  const Scene back = parse_scene(scene_to_json(s), s.path);
  EXPECT_EQ(scene_to_json(back), scene_to_json(s));

  const auto message = [&](const std::string& optimizer) {
    try {
      load_scene(scene_with(optimizer));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  for (const char* decay : {"0", "-0.5", "1.5"}) {
    EXPECT_NE(message(std::string("\"decay\": ") + decay)
                  .find("optimizer.decay: expected a number in (0, 1]"),
              std::string::npos)
        << decay;
  }
  EXPECT_NE(message("\"tolerance\": -1").find("optimizer.tolerance: expected a number >= 0"),
            std::string::npos);
  EXPECT_NE(message("\"method\": \"sgd\"")
                .find("optimizer.method: expected \"reps\", \"pi2\" or \"cma-es\""),
            std::string::npos);
  EXPECT_NE(message("\"deliver\": \"first\"").find("optimizer.deliver: expected"),
            std::string::npos);
  EXPECT_NE(message("\"covariance\": \"full\"").find("optimizer.covariance: expected"),
            std::string::npos);
}

}  // namespace
}  // namespace isoemp

namespace isoemp {
namespace {

TEST(Scene, TimingBlockAndAccelerationNoneRoundTrip) {
  const std::string robots = test::asset("robots/planar3r.urdf");
  const std::string demo = test::asset("demos/letter_a.csv");
  const std::string text = "{\"robot\": {\"urdf\": \"" + robots + "\"}, \"demonstration\": "
                           "{\"file\": \"" + demo + "\"}, \"timing\": {\"mode\": \"fastest\", "
                           "\"rate\": 250, \"grid\": 800, \"torque\": false}, \"limits\": "
                           "{\"acceleration\": \"none\", \"jerk\": 40}}";
  const Scene s = parse_scene(text, "t.json");
  EXPECT_EQ(s.timing.mode, TimingMode::kFastest);
  EXPECT_EQ(s.timing.rate, 250.0);
  EXPECT_EQ(s.timing.grid, 800);
  EXPECT_FALSE(s.timing.torque);
  EXPECT_TRUE(s.limits.acceleration_none);
  ASSERT_EQ(s.limits.jerk.size(), 1u);
  const Scene again = parse_scene(scene_to_json(s), "t.json");
  EXPECT_EQ(again.timing.mode, TimingMode::kFastest);
  EXPECT_EQ(again.timing.grid, 800);
  EXPECT_TRUE(again.limits.acceleration_none);
  EXPECT_FALSE(again.v4_given);  // an absent v4 stays absent
  const auto p = build_problem(s);
  EXPECT_TRUE(std::isinf(p->cost.joint_limits().acceleration[0]));
  EXPECT_EQ(p->cost.joint_limits().jerk.size(), 3);
  const auto refused = [&](const std::string& block, const std::string& expected) {
    try {
      parse_scene("{\"robot\": {\"urdf\": \"" + robots + "\"}, \"demonstration\": {\"file\": \"" +
                      demo + "\"}, " + block + "}",
                  "t.json");
      ADD_FAILURE() << block;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused("\"timing\": {\"mode\": \"slow\"}", "t.json: timing.mode: expected \"follow\"");
  refused("\"timing\": {\"rate\": 0}", "t.json: timing.rate: expected a number");
  refused("\"timing\": {\"speed\": 1}", "t.json: timing.speed: unknown key");
  refused("\"limits\": {\"jerk\": -1}", "t.json: limits.jerk: expected a number > 0");
  refused("\"limits\": {\"acceleration\": \"fast\"}", "t.json: limits.acceleration: expected");
}

}  // namespace
}  // namespace isoemp
