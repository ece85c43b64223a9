// Two isoemp run into the same --out: the folder ends with one complete, consistent result.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace {

namespace fs = std::filesystem;
using isoemp::test::read_text_file;

const std::string kLetter = isoemp::test::asset("scenes/letter_a_planar3r.json");

// Starts isoemp in the background; its exit status lands in `rc_file` once it ends.
void start_in_background(const std::string& args, const std::string& rc_file) {
  fs::remove(rc_file);
  const std::string command = "(env -u DISPLAY " + std::string(ISOEMP_CLI) + " " + args +
                              " >/dev/null 2>&1; echo $? >" + rc_file + ".part; mv " + rc_file +
                              ".part " + rc_file + ") &";
  ASSERT_EQ(std::system(command.c_str()), 0);
}

// Waits (without a deadline the suite could hit: ctest's own timeout is the guard) for a file.
void wait_for(const std::string& file) {
  while (!fs::exists(file)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

std::string run_args(int seed, const std::string& out) {
  return "run " + kLetter + " --updates 100 --rollouts 10 --threads 1 --quiet --seed " +
         std::to_string(seed) + " --out " + out;
}

// What one run alone writes for `seed`.
std::string reference_joints(int seed) {
  const std::string out = isoemp::test::temp_path("concurrent_ref_" + std::to_string(seed));
  fs::remove_all(out);
  EXPECT_EQ(isoemp::test::run_isoemp(run_args(seed, out)), 0);
  return read_text_file(out + "/joints.csv");
}

TEST(ConcurrentRun, SecondWriterIsRefusedWhileTheFirstHoldsTheFolder) {
  const std::string out = isoemp::test::temp_path("concurrent_out");
  const std::string rc = isoemp::test::temp_path("concurrent_rc");
  fs::remove_all(out);
  start_in_background(run_args(1, out), rc);
  wait_for(out + "/.isoemp.lock");  // the first run has its inputs and holds the folder

  std::string err;
  const int status = isoemp::test::run_isoemp(run_args(2, out), &err);
  wait_for(rc);
  EXPECT_EQ(read_text_file(rc), "0\n");
  if (status == 0) {
    // The first run ended before the second looked: then they did not overlap at all.
    GTEST_SKIP() << "the first run finished before the second started";
  }
  EXPECT_EQ(status, 2) << err;
  EXPECT_NE(err.find("another isoemp run is writing results here"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;

  // The folder holds the first run's complete result and no lock left behind.
  const auto summary = nlohmann::json::parse(read_text_file(out + "/summary.json"));
  EXPECT_EQ(summary["seed"].get<int>(), 1);
  EXPECT_EQ(read_text_file(out + "/joints.csv"), reference_joints(1));
  EXPECT_FALSE(fs::exists(out + "/.isoemp.lock"));
}

TEST(ConcurrentRun, TwoRunsStartedTogetherLeaveOneConsistentResult) {
  const std::string out = isoemp::test::temp_path("concurrent_together");
  const std::string rc1 = isoemp::test::temp_path("concurrent_rc1");
  const std::string rc2 = isoemp::test::temp_path("concurrent_rc2");
  fs::remove_all(out);
  start_in_background(run_args(1, out), rc1);
  start_in_background(run_args(2, out), rc2);
  wait_for(rc1);
  wait_for(rc2);
  const std::string s1 = read_text_file(rc1), s2 = read_text_file(rc2);
  // Either one was refused (exit 2), or they happened not to overlap and both succeeded.
  EXPECT_TRUE((s1 == "0\n" && s2 == "2\n") || (s1 == "2\n" && s2 == "0\n") ||
              (s1 == "0\n" && s2 == "0\n"))
      << s1 << s2;
  // Whichever wrote last, every file is from that one run.
  const auto summary = nlohmann::json::parse(read_text_file(out + "/summary.json"));
  const int seed = summary["seed"].get<int>();
  ASSERT_TRUE(seed == 1 || seed == 2);
  EXPECT_EQ(read_text_file(out + "/joints.csv"), reference_joints(seed));
  const auto used = nlohmann::json::parse(read_text_file(out + "/scene.json"));
  EXPECT_EQ(used["optimizer"]["seed"].get<int>(), seed);
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}

}  // namespace
