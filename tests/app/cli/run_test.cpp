// isoemp run and isoemp bench run end to end.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_runner.h"
#include "support/test_paths.h"

namespace {

const std::string kLetter = isoemp::test::asset("scenes/letter_a_planar3r.json");

TEST(RunCommand, WritesEveryResultFile) {
  const std::string out = isoemp::test::temp_path("run_files");
  std::filesystem::remove_all(out);
  std::string err;
  ASSERT_EQ(
      isoemp::test::run_isoemp("run " + kLetter + " --updates 3 --rollouts 6 --out " + out, &err),
      0)
      << err;
  for (const char* f :
       {"summary.json", "joints.csv", "trajectory.csv", "costs.csv", "scene.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  }
  const auto summary = nlohmann::json::parse(isoemp::test::read_text_file(out + "/summary.json"));
  for (const char* key : {"initial", "final", "updates", "seconds", "converged", "T_WD",
                          "mean_ik_error_m", "max_ik_error_m", "mean_deviation_m", "seed"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  for (const char* key : {"total", "ik", "dissimilarity", "collision", "via_point"}) {
    EXPECT_TRUE(summary["final"].contains(key)) << key;
  }
  EXPECT_EQ(summary["updates"].get<int>(), 3);
  EXPECT_EQ(summary["T_WD"].size(), 4u);
  // joints.csv: header + 240 samples; costs.csv: header + updates 0..3.
  const std::string joints = isoemp::test::read_text_file(out + "/joints.csv");
  EXPECT_EQ(std::count(joints.begin(), joints.end(), '\n'), 241);
  EXPECT_EQ(joints.substr(0, joints.find('\n')), "t,joint_1,joint_2,joint_3");
  const std::string costs = isoemp::test::read_text_file(out + "/costs.csv");
  EXPECT_EQ(std::count(costs.begin(), costs.end(), '\n'), 5);
  // The copied scene runs again from the results folder.
  ASSERT_EQ(isoemp::test::run_isoemp(
                "run " + out + "/scene.json --updates 0 --out " + out + "/again --quiet", &err),
            0)
      << err;
  // Plain progress lines when stderr is not a terminal.
  ASSERT_EQ(
      isoemp::test::run_isoemp("run " + kLetter + " --updates 2 --rollouts 4 --out " + out, &err),
      0);
  EXPECT_NE(err.find("update 2/2 cost"), std::string::npos) << err;
}

TEST(RunCommand, SameSeedSameSummaryForOneAndTwoThreads) {
  const std::string a = isoemp::test::temp_path("run_t1");
  const std::string b = isoemp::test::temp_path("run_t2");
  ASSERT_EQ(
      isoemp::test::run_isoemp("run " + kLetter +
                               " --updates 5 --rollouts 8 --seed 7 --threads 1 --quiet --out " + a),
      0);
  ASSERT_EQ(
      isoemp::test::run_isoemp("run " + kLetter +
                               " --updates 5 --rollouts 8 --seed 7 --threads 2 --quiet --out " + b),
      0);
  auto sa = nlohmann::json::parse(isoemp::test::read_text_file(a + "/summary.json"));
  auto sb = nlohmann::json::parse(isoemp::test::read_text_file(b + "/summary.json"));
  EXPECT_GT(sa["seconds"].get<double>(), 0.0);
  sa.erase("seconds");
  sa["timing"].erase("solve_seconds");  // the timing's wall time too  // wall time is the one field that may differ
  sb.erase("seconds");
  sb["timing"].erase("solve_seconds");
  EXPECT_EQ(sa.dump(), sb.dump());
  EXPECT_EQ(sa["seed"].get<int>(), 7);
  EXPECT_EQ(isoemp::test::read_text_file(a + "/joints.csv"),
            isoemp::test::read_text_file(b + "/joints.csv"));
}

TEST(RunCommand, BadSceneIsOneLineAndStatus2) {
  const std::string path = isoemp::test::temp_path("bad_run_scene.json");
  std::ofstream(path)
      << R"({"robot": {"urdf": "x.urdf"}, "demonstration": {"file": "d.csv"}, "weights": {"v9": 1}})";
  std::string err;
  EXPECT_EQ(isoemp::test::run_isoemp("run " + path, &err), 2);
  EXPECT_NE(err.find("weights.v9: unknown key"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(isoemp::test::run_isoemp("run /no/scene.json", &err), 2);
  EXPECT_NE(err.find("/no/scene.json: cannot open scene file"), std::string::npos) << err;
}

TEST(BenchRun, PrintsThreeWaysAndTheRatioLine) {
  std::string out, err;
  ASSERT_EQ(
      isoemp::test::run_isoemp("bench run " + kLetter + " --updates 2 --rollouts 4", &err, &out), 0)
      << err;
  for (const char* row : {"lm", "kdl-lma", "paper"})
    EXPECT_NE(out.find(row), std::string::npos) << out;
  double kdl = 0, paper = 0;
  int threads = 0;
  const std::string last = out.substr(out.rfind("ratio "));
  ASSERT_EQ(std::sscanf(last.c_str(), "ratio kdl=%lf paper=%lf threads=%d", &kdl, &paper, &threads),
            3)
      << last;
  EXPECT_GT(kdl, 0);
  EXPECT_GT(paper, 0);
  EXPECT_GE(threads, 1);
  // One thread against all: the same seed gives the same result on any number of threads.
  const size_t at = out.find("threads: 1 -> ");
  ASSERT_NE(at, std::string::npos) << out;
  int J = 0;
  double speedup = 0;
  ASSERT_EQ(std::sscanf(out.c_str() + at, "threads: 1 -> %d speed-up %lfx", &J, &speedup), 2)
      << out;
  EXPECT_EQ(J, threads);
  EXPECT_GT(speedup, 0);
  EXPECT_NE(out.find("same final cost"), std::string::npos) << out;
  // With one thread per usable core, the line of what each core does alone and side by side
  // with the others, and the ceiling.
  const size_t cores = out.find("cores: one thread pinned to each core takes");
  if (threads > 1) {
    ASSERT_NE(cores, std::string::npos) << out;
    const std::string line = out.substr(cores, out.find('\n', cores) - cores);
    const std::regex core_time("core [0-9]+: [0-9.]+ s");
    const auto listed = std::distance(std::sregex_iterator(line.begin(), line.end(), core_time),
                                      std::sregex_iterator());
    EXPECT_EQ(listed, 2 * threads) << line;
    EXPECT_NE(line.find("; side by side, core "), std::string::npos) << line;
    const size_t reach = line.find("threads can reach ");
    ASSERT_NE(reach, std::string::npos) << line;
    EXPECT_GT(std::atof(line.c_str() + reach + 18), 0.5) << line;
  } else {
    EXPECT_EQ(cores, std::string::npos) << out;
  }
}

// The shipped golf scene (T = 360): the bench's long search must fit the history's memory
// limit, which a fixed million updates did not.
TEST(BenchEdit, MeasuresBothPhasesOnTheShippedGolfScene) {
  // Its own editor settings folder, away from the editor tests running beside it.
  setenv("ISOEMP_CONFIG_DIR", isoemp::test::temp_path("bench_edit_config").c_str(), 1);
  std::string out, err;
  ASSERT_EQ(isoemp::test::run_isoemp("bench edit " + isoemp::test::asset("scenes/golf_lwr4.json") +
                                         " --frames 10 --size 320x200",
                                     &err, &out),
            0)
      << err << out;
  double ratio = 0, fps = 0, ups = 0;
  const size_t at = out.rfind("ratio optimizing/idle=");
  ASSERT_NE(at, std::string::npos) << out;
  ASSERT_EQ(
      std::sscanf(out.c_str() + at, "ratio optimizing/idle=%lf fps=%lf updates_per_second=%lf",
                  &ratio, &fps, &ups),
      3)
      << out;
  EXPECT_GT(fps, 0);
  EXPECT_GE(ups, 0);  // how many depends on the machine (an ASan build may finish none)
}

TEST(BenchScaling, PrintsTheSweepsAndWritesTheCsvAndThePlot) {
  const std::string dir = isoemp::test::temp_path("bench_scaling");
  std::filesystem::remove_all(dir);
  std::string out, err;
  ASSERT_EQ(isoemp::test::run_isoemp("bench scaling --quick --updates 1 --out " + dir, &err, &out),
            0)
      << err;
  for (const char* sweep : {"\nT ", "\nN ", "\nrollouts ", "\nrobot "}) {
    EXPECT_NE(out.find(sweep), std::string::npos) << sweep << "\n" << out;
  }
  double kT = 0, kN = 0, kK = 0;
  const std::string last = out.substr(out.rfind("exponents"));
  EXPECT_EQ(
      std::sscanf(last.c_str(), "exponents (time ~ x^k) T=%lf N=%lf rollouts=%lf", &kT, &kN, &kK),
      3)
      << last;
  const std::string csv = isoemp::test::read_text_file(dir + "/scaling.csv");
  EXPECT_EQ(csv.rfind("sweep,robot,T,N,rollouts,dof,seconds", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 + 2 + 2 + 2) << csv;
  EXPECT_NE(csv.find("T,lwr4,90,20,30,7,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("N,lwr4,360,40,30,7,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("robot,planar3r,"), std::string::npos) << csv;
  EXPECT_TRUE(std::filesystem::exists(dir + "/scaling.png"));
}

}  // namespace

namespace {

TEST(RenderCommand, DrawsWithoutAnyDisplay) {
  const std::string png = isoemp::test::temp_path("render_cli.png");
  std::string err;
  ASSERT_EQ(
      isoemp::test::run_isoemp("render " + kLetter + " --png " + png + " --size 320x240", &err), 0)
      << err;
  EXPECT_TRUE(std::filesystem::exists(png));
  std::ifstream in(png, std::ios::binary);
  char magic[8];
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(RenderCommand, DrawsAResultAtATimeWithACamera) {
  const std::string out = isoemp::test::temp_path("render_result");
  ASSERT_EQ(
      isoemp::test::run_isoemp("run " + kLetter + " --updates 2 --rollouts 4 --quiet --out " + out),
      0);
  std::string err;
  EXPECT_EQ(isoemp::test::run_isoemp(
                "render " + kLetter + " --result " + out +
                    " --time 1.0 --camera 30,40,2.5,0.6,0.2,0 --size 200x150 --ghosts 3 --png " +
                    out + "/view.png",
                &err),
            0)
      << err;
  EXPECT_TRUE(std::filesystem::exists(out + "/view.png"));
}

TEST(RenderCommand, BadOptionsAreOneLineAndStatus2) {
  std::string err;
  EXPECT_EQ(isoemp::test::run_isoemp("render " + kLetter + " --png x.png --size 12by4", &err), 2);
  EXPECT_NE(err.find("--size: expected WIDTHxHEIGHT"), std::string::npos) << err;
  EXPECT_EQ(isoemp::test::run_isoemp("render " + kLetter + " --png x.png --camera 1,2", &err), 2);
  EXPECT_NE(err.find("--camera: expected azimuth,elevation,distance"), std::string::npos) << err;
  EXPECT_EQ(
      isoemp::test::run_isoemp("render " + kLetter + " --png x.png --result /no/results", &err), 2);
  EXPECT_NE(err.find("/no/results/summary.json: cannot open"), std::string::npos) << err;
}

TEST(RunCommand, WritesFinalPngAndFrames) {
  const std::string out = isoemp::test::temp_path("run_pictures");
  std::string err;
  ASSERT_EQ(
      isoemp::test::run_isoemp(
          "run " + kLetter +
              " --updates 2 --rollouts 4 --quiet --png --frames 3 --size 160x120 --out " + out,
          &err),
      0)
      << err;
  for (const char* f : {"final.png", "frame_0000.png", "frame_0001.png", "frame_0002.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  }
  EXPECT_FALSE(std::filesystem::exists(out + "/frame_0003.png"));
}

}  // namespace
