// The isoemp executable end to end: outputs, and bad input -> one line on stderr, status 2.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_paths.h"

namespace {

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

CliRun run(const std::string& args) {
  // ctest runs test cases in parallel processes: one stderr file each.
  std::string err_path = ::testing::TempDir() + "isoemp_cli_stderr_XXXXXX";
  close(mkstemp(err_path.data()));
  const std::string command = std::string(ISOEMP_CLI) + " " + args + " 2>" + err_path;
  CliRun r;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path);
  r.err.assign(std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>());
  std::remove(err_path.c_str());
  return r;
}

const std::string kLwr = isoemp::test::asset("robots/lwr4.urdf");

TEST(Cli, FkPrintsPositionAndRowMajorRotation) {
  const CliRun r = run("fk " + kLwr + " --q 0,0,0,0,0,0,0");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["position"][2].get<double>(), 1.1785, 1e-12);
  EXPECT_NEAR(j["rotation"][0][0].get<double>(), 1.0, 1e-12);
  // IRB 140 tool0 at zero: z along base x, so rotation row 0 is (0, 0, 1).
  const CliRun irb = run("fk " + isoemp::test::asset("robots/irb140.urdf") + " --q 0,0,0,0,0,0");
  const auto k = nlohmann::json::parse(irb.out);
  EXPECT_NEAR(k["rotation"][0][2].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(k["rotation"][2][0].get<double>(), -1.0, 1e-12);
}

TEST(Cli, FkSelectsTheChain) {
  const CliRun r = run("fk " + kLwr + " --base lwr_1_link --tip lwr_3_link --q 0,0");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["position"][2].get<double>(), 0.4005, 1e-12);
}

TEST(Cli, IkReachesWhatFkPrinted) {
  const CliRun fk = run("fk " + kLwr + " --q 0.3,0.4,0.1,-0.8,0.2,0.5,0.1");
  const auto pose = nlohmann::json::parse(fk.out);
  const auto& p = pose["position"];
  char position[128];
  std::snprintf(position, sizeof position, "%.12f,%.12f,%.12f", p[0].get<double>(),
                p[1].get<double>(), p[2].get<double>());
  const CliRun ik = run("ik " + kLwr + " --position " + position);
  ASSERT_EQ(ik.status, 0) << ik.err;
  const auto j = nlohmann::json::parse(ik.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_LT(j["error"].get<double>(), 1e-6);
  EXPECT_EQ(j["q"].size(), 7u);
  EXPECT_GE(j["iterations"].get<int>(), 1);
  const CliRun pose_ik = run("ik " + kLwr + " --position " + position + " --rpy 3.1,0.2,0.1");
  ASSERT_EQ(pose_ik.status, 0) << pose_ik.err;
  EXPECT_TRUE(nlohmann::json::parse(pose_ik.out).contains("converged"));
}

TEST(Cli, UnreachableIkStillAnswersWithConvergedFalse) {
  const CliRun r = run("ik " + kLwr + " --position 3,0,0 --restarts 0");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["converged"].get<bool>());
  EXPECT_GT(j["error"].get<double>(), 1.0);
}

struct BadCase {
  std::string args;
  std::string message;
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << "'" << c.message << "'"; }

class CliBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliBadInput, OneClearLineAndStatus2) {
  const CliRun r = run(GetParam().args);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInput,
    ::testing::Values(
        BadCase{"fk /no/such.urdf --q 0", "/no/such.urdf: cannot open URDF file"},
        BadCase{
            "fk " +
                isoemp::test::write_temp_file("malformed.urdf", "<robot name='x'><link name='a'") +
                " --q 0",
            "malformed.urdf: not a valid URDF"},
        BadCase{"fk " + kLwr + " --tip nowhere --q 0", "unknown link 'nowhere'"},
        BadCase{"fk " +
                    isoemp::test::write_temp_file(
                        "fork.urdf",
                        "<robot name='f'><link name='b'/><link name='l'/><link name='r'/>"
                        "<joint name='jl' type='continuous'><parent link='b'/><child "
                        "link='l'/></joint><joint name='jr' type='continuous'><parent "
                        "link='b'/><child link='r'/></joint></robot>") +
                    " --q 0",
                "branching tree"},
        BadCase{"fk " + kLwr + " --q 0,0,0", "--q: expected 7 joint values"},
        BadCase{"fk " + kLwr + " --q 0,a,0,0,0,0,0", "--q: 'a' is not a number"},
        BadCase{"ik " + kLwr + " --position 1,2", "--position: expected 3 numbers, got 2"},
        BadCase{"ik " + kLwr + " --position 1,2,x", "'x' is not a number"},
        BadCase{"ik " + kLwr + " --position 0.3,0,0.5 --seed 0,0",
                "--seed: expected 7 joint values"},
        BadCase{"ik " + kLwr + " --position 0.3,0,0.5 --method newton",
                "unknown IK method 'newton'"},
        BadCase{"ik " + kLwr + " --position 0.3,0,0.5 --method kdl-nrjl",
                "KDL NR_JL solves full poses only"},
        BadCase{"fk", "urdf is required"}, BadCase{"teleport", "teleport"}));

TEST(Cli, HelpDescribesEveryCommand) {
  const CliRun r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* word : {"fk", "ik", "bench"}) EXPECT_NE(r.out.find(word), std::string::npos);
  const CliRun ik = run("ik --help");
  for (const char* word : {"--position", "--rpy", "--seed", "--method", "--restarts"}) {
    EXPECT_NE(ik.out.find(word), std::string::npos) << word;
  }
}

TEST(Cli, BenchIkPrintsTableAndRatioLine) {
  const CliRun r = run("bench ik " + isoemp::test::asset("robots/irb140.urdf") + " --count 50");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("kdl NR_JL"), std::string::npos);
  const std::string last = r.out.substr(r.out.rfind("ratio "));
  double warm = 0, random = 0, success = 0;
  ASSERT_EQ(
      std::sscanf(last.c_str(), "ratio warm=%lf random=%lf success=%lf", &warm, &random, &success),
      3)
      << last;
  EXPECT_GT(warm, 0.0);
  EXPECT_GT(random, 0.0);
  EXPECT_GT(success, 90.0);
  const size_t medians = r.out.find("by medians: ");
  ASSERT_NE(medians, std::string::npos) << r.out;
  double warm_median = 0, random_median = 0;
  ASSERT_EQ(std::sscanf(r.out.c_str() + medians, "by medians: warm=%lf random=%lf", &warm_median,
                        &random_median),
            2);
  EXPECT_GT(warm_median, 0.0);
  EXPECT_GT(random_median, 0.0);
}

}  // namespace
