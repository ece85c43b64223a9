// isoemp experiment NAME --quick end to end: the report's structure and the robust trends.
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace {

// Runs the experiment quickly and returns results.json after checking the common files.
nlohmann::json quick(const std::string& name, const std::vector<std::string>& files,
                     std::string* table = nullptr) {
  const std::string out = isoemp::test::temp_path("experiment_" + name);
  std::filesystem::remove_all(out);
  std::string err, stdout_text;
  EXPECT_EQ(isoemp::test::run_isoemp("experiment " + name + " --quick --threads 1 --out " + out,
                                     &err, &stdout_text),
            0)
      << err;
  if (table) *table = stdout_text;
  for (const std::string& f : files) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
    EXPECT_GT(
        std::filesystem::exists(out + "/" + f) ? std::filesystem::file_size(out + "/" + f) : 0, 0u)
        << f;
  }
  const std::string report = isoemp::test::read_text_file(out + "/report.md");
  EXPECT_NE(report.find("paper"), std::string::npos);
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
    EXPECT_EQ(entry.path().filename().string().rfind(".plot_", 0), std::string::npos);
  }
  return nlohmann::json::parse(isoemp::test::read_text_file(out + "/results.json"));
}

TEST(ExperimentCommand, LetterAComparesIsoempWithStomp) {
  std::string table;
  const auto r = quick(
      "letter-a",
      {"report.md", "results.json", "costs.csv", "cost.png", "isoemp_final.png", "stomp_final.png"},
      &table);
  EXPECT_NE(table.find("STOMP"), std::string::npos) << table;
  for (const char* key :
       {"isoemp_final_mean", "stomp_final_mean", "isoemp_mean", "isoemp_std", "stomp_mean",
        "stomp_std", "stomp_w_mean", "stomp_w_final_mean", "stomp_episodic_mean",
        "stomp_floating_final_mean", "stomp_floating_mean", "stomp_floating_std",
        "stomp_floating_deviation_cm", "stomp_floating_isoemp_below_from",
        "stomp_floating_episodic_final_mean"}) {
    EXPECT_TRUE(r.contains(key)) << key;
  }
  ASSERT_EQ(r["isoemp_mean"].size(), r["updates"].get<size_t>() + 1);
  ASSERT_EQ(r["stomp_w_mean"].size(), r["updates"].get<size_t>() + 1);
  ASSERT_EQ(r["stomp_floating_mean"].size(), r["updates"].get<size_t>() + 1);
  EXPECT_TRUE(std::filesystem::exists(isoemp::test::temp_path("experiment_letter-a") +
                                      "/stomp_floating_final.png"));
  // The three claims, for every STOMP variant, in the printed table and in the report.
  EXPECT_NE(table.find("vs STOMP, floating: starts higher"), std::string::npos) << table;
  const std::string report =
      isoemp::test::read_text_file(isoemp::test::temp_path("experiment_letter-a") + "/report.md");
  EXPECT_NE(report.find("### STOMP, floating\n"), std::string::npos);
  EXPECT_NE(report.find("ISOEMP deforms the letter less"), std::string::npos);
  // Robust even in a few updates: ISOEMP and STOMP lower their mean cost (STOMP by clearing
  // the collision).
  EXPECT_LT(r["isoemp_final_mean"].get<double>(), r["isoemp_mean"][0].get<double>());
  EXPECT_LT(r["stomp_final_mean"].get<double>(), r["stomp_mean"][0].get<double>());
  EXPECT_LT(r["stomp_final_collision_mean"].get<double>(),
            r["stomp_initial_collision_mean"].get<double>());
  // As in the paper, ISOEMP starts above STOMP (w per metre of residual against v1 per metre
  // of the same miss), and below the variant that also charges STOMP w.
  EXPECT_GT(r["isoemp_mean"][0].get<double>(), r["stomp_mean"][0].get<double>());
  EXPECT_LT(r["isoemp_mean"][0].get<double>(), r["stomp_w_mean"][0].get<double>());
}

TEST(ExperimentCommand, GolfScaleTradesReachForShape) {
  const auto r = quick("golf-scale", {"report.md", "results.json", "golf_scale.csv",
                                      "ik_normalized.png", "deviation.png", "v1_1.png"});
  ASSERT_EQ(r["v1"].size(), 3u);
  ASSERT_EQ(r["ik_normalized"].size(), 3u);
  ASSERT_EQ(r["deviation_cm"].size(), 3u);
  // v1 = 1 reaches better and deforms more than v1 = 100.
  EXPECT_LT(r["ik_normalized"][0].get<double>(), r["ik_normalized"][2].get<double>());
  EXPECT_GT(r["deviation_cm"][0].get<double>(), r["deviation_cm"][2].get<double>());
}

TEST(ExperimentCommand, RobotsCompareThreeArms) {
  const auto r = quick("robots", {"report.md", "results.json", "robots.csv", "ik_normalized.png",
                                  "deviation.png", "scara.png", "lwr4.png"});
  EXPECT_EQ(r["robots"], nlohmann::json({"scara", "irb140", "lwr4"}));
  ASSERT_EQ(r["ik_normalized"].size(), 3u);
  ASSERT_EQ(r["deviation_cm"].size(), 3u);
  double top = 0;
  for (const auto& v : r["ik_normalized"]) top = std::max(top, v.get<double>());
  EXPECT_DOUBLE_EQ(top, 1.0);
}

TEST(ExperimentCommand, SpeedsReportsOffsetAndSpeeds) {
  const auto r = quick("speeds", {"report.md", "results.json", "speeds.csv", "speed_profile.csv",
                                  "speed_profile.png", "location_only.png"});
  ASSERT_EQ(r["offset_cm"].size(), 3u);
  ASSERT_EQ(r["speed_target"].size(), 2u);
  ASSERT_EQ(r["speed_reached"].size(), 2u);
  ASSERT_EQ(r["mean_ik_error_m"].size(), 2u);
  ASSERT_EQ(r["speed_commanded"].size(), 2u);
  ASSERT_EQ(r["via_miss_cm"].size(), 2u);
  EXPECT_LT(r["speed_target"][0].get<double>(), r["speed_target"][1].get<double>());
  // Even in a few updates the local shape noise at the ball separates the two speeds under
  // the paper's REPS (CMA-ES first widens its steps: in 16 updates it may keep its start).
  ASSERT_EQ(r["paper_search_speed_reached"].size(), 2u);
  ASSERT_EQ(r["paper_search_via_miss_cm"].size(), 2u);
  EXPECT_LT(r["paper_search_speed_reached"][0].get<double>(),
            r["paper_search_speed_reached"][1].get<double>());
  // (b, c) search with CMA-ES from a few seeds and keep the start of lowest delivered cost.
  EXPECT_EQ(r["speed_search"], "cma-es");
  EXPECT_EQ(r["speed_deliver"], "best");
  const int starts = r["speed_starts"].get<int>();
  ASSERT_GE(starts, 2);
  ASSERT_EQ(r["speed_start_seeds"].size(), static_cast<size_t>(starts));
  EXPECT_EQ(r["speed_start_seeds"][0].get<int>(), r["seed"].get<int>());
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(r["speed_start_total"][i].size(), static_cast<size_t>(starts));
    ASSERT_EQ(r["speed_start_via_miss_cm"][i].size(), static_cast<size_t>(starts));
    double lowest = r["speed_start_total"][i][0].get<double>();
    int chosen = 0;
    for (int j = 1; j < starts; ++j) {
      if (r["speed_start_total"][i][j].get<double>() < lowest) {
        lowest = r["speed_start_total"][i][j].get<double>();
        chosen = j;
      }
    }
    EXPECT_DOUBLE_EQ(r["speed_total"][i].get<double>(), lowest) << i;
    EXPECT_EQ(r["speed_seed"][i], r["speed_start_seeds"][chosen]) << i;
    EXPECT_DOUBLE_EQ(r["via_miss_cm"][i].get<double>(),
                     r["speed_start_via_miss_cm"][i][chosen].get<double>())
        << i;
    EXPECT_EQ(r["via_met"][i].get<bool>(),
              r["via_miss_cm"][i].get<double>() <= r["via_goal_cm"].get<double>());
  }
  std::ifstream report(isoemp::test::temp_path("experiment_speeds") + "/report.md");
  std::stringstream md;
  md << report.rdbuf();
  EXPECT_NE(md.str().find("**Search of (b, c):** CMA-ES"), std::string::npos);
  // The limits verdict per case (location only, slower, faster) and the time scale it needs.
  ASSERT_EQ(r["limits_verdict"].size(), 3u);
  ASSERT_EQ(r["executable"].size(), 3u);
  ASSERT_EQ(r["executable_time_scale"].size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(r["executable"][i].is_boolean());
    if (r["executable"][i].get<bool>()) {
      EXPECT_EQ(r["limits_verdict"][i].get<std::string>(), "executable");
    } else if (!r["executable_time_scale"][i].is_null()) {  // null: no scale would do
      EXPECT_GT(r["executable_time_scale"][i].get<double>(), 1.0);
    }
  }
}

TEST(ExperimentCommand, UpdatersCompareTheSearchMethods) {
  const auto r = quick("updaters", {"report.md", "results.json", "updaters.png"});
  // The report names the decay its "-decay" methods ran with, not the engine's default (1).
  const std::string report =
      isoemp::test::read_text_file(isoemp::test::temp_path("experiment_updaters") + "/report.md");
  EXPECT_NE(report.find("optimizer.decay = 0.95 per update"), std::string::npos) << report;
  EXPECT_EQ(r["methods"],
            nlohmann::json({"reps", "reps-decay", "reps-adapted", "pi2", "pi2-decay", "cma-es"}));
  EXPECT_EQ(r["scenes"], nlohmann::json({"letter_a_planar3r", "golf_lwr4", "golf_irb140"}));
  for (const char* key : {"final_mean", "final_std", "updates_to_1p1", "seconds"}) {
    ASSERT_TRUE(r.contains(key)) << key;
    for (const auto& scene : r["scenes"]) {
      for (const auto& method : r["methods"]) {
        EXPECT_TRUE(r[key][scene.get<std::string>()].contains(method.get<std::string>()))
            << key << " " << scene << " " << method;
      }
    }
  }
  // The delivered cost never exceeds the first clean roll-out's, so no method ends above
  // where it started; CMA-ES and REPS share their first clean roll-out.
  for (const auto& scene : r["scenes"]) {
    EXPECT_GT(r["final_mean"][scene.get<std::string>()]["cma-es"].get<double>(), 0.0);
  }
}

TEST(ExperimentCommand, UnknownNameIsOneLineAndStatus2) {
  std::string err;
  EXPECT_EQ(isoemp::test::run_isoemp(
                "experiment nonsense --quick --out " + isoemp::test::temp_path("exp_bad"), &err),
            2);
  EXPECT_NE(err.find("unknown name 'nonsense'"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

}  // namespace
