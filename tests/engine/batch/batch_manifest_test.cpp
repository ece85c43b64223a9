// Batch manifests: every combination in a stable order, names, globs, overrides, and the
// errors of a bad manifest (each naming the manifest, the job and the JSON path).
#include "batch/batch_manifest.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "batch/batch_summary.h"
#include "common/error.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

namespace fs = std::filesystem;
const std::string kLetter = test::asset("scenes/letter_a_planar3r.json");

std::string manifest(const std::string& name, const std::string& vary,
                     const std::string& extra = "") {
  return test::write_temp_file(
      name, "{\"scene\": \"" + kLetter + "\", \"vary\": {" + vary + "}" + extra + "}");
}

std::string error_of(const std::string& path) {
  try {
    load_batch_manifest(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(BatchManifest, EveryCombinationLastKeyFastest) {
  const std::string path =
      manifest("combinations.json", "\"weights.v1\": [1, 10], \"optimizer.seed\": [1, 2, 3]");
  const BatchManifest m = load_batch_manifest(path);
  ASSERT_EQ(m.jobs.size(), 6u);
  EXPECT_EQ(m.keys, (std::vector<std::string>{"weights.v1", "optimizer.seed"}));
  const char* names[] = {"v1-1_seed-1",  "v1-1_seed-2",  "v1-1_seed-3",
                         "v1-10_seed-1", "v1-10_seed-2", "v1-10_seed-3"};
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(m.jobs[j].index, j);
    EXPECT_EQ(m.jobs[j].name, names[j]);
    EXPECT_DOUBLE_EQ(m.jobs[j].scene.weights.v1, j < 3 ? 1.0 : 10.0);
    EXPECT_EQ(m.jobs[j].scene.optimizer.seed, static_cast<std::uint64_t>(j % 3 + 1));
  }
  EXPECT_EQ(m.jobs[4].values, (std::vector<std::string>{"10", "2"}));
  // The same manifest gives the same jobs and inputs; different values, different inputs.
  const BatchManifest again = load_batch_manifest(path);
  EXPECT_EQ(again.jobs[5].inputs, m.jobs[5].inputs);
  EXPECT_NE(m.jobs[4].inputs, m.jobs[5].inputs);
  EXPECT_EQ(m.out, "results/" + fs::path(path).stem().string());  // beside the current folder
}

TEST(BatchManifest, ArrayIndicesSetAndCommandLineOverrides) {
  const std::string path =
      manifest("indices.json", "\"obstacles.0.radius\": [0.04, 0.06]",
               ", \"set\": {\"shape.basis\": 12}, \"out\": \"sweep\", \"png\": false");
  BatchOverrides o;
  o.updates = 3;
  const BatchManifest m = load_batch_manifest(path, o);
  ASSERT_EQ(m.jobs.size(), 2u);
  EXPECT_EQ(m.jobs[0].name, "radius-0.04");
  EXPECT_DOUBLE_EQ(m.jobs[1].scene.obstacles.at(0).radius, 0.06);
  EXPECT_EQ(m.jobs[1].scene.shape.basis, 12);
  EXPECT_EQ(m.jobs[1].scene.optimizer.updates, 3);
  EXPECT_FALSE(m.png);
  EXPECT_EQ(m.out, (fs::path(path).parent_path() / "sweep").string());
}

TEST(BatchManifest, GlobsRelativeToTheManifestSortedAndNamedByStem) {
  const fs::path dir = test::temp_path("glob_batch");
  fs::remove_all(dir);
  fs::create_directories(dir / "captures");
  for (const char* f : {"b.csv", "a.csv", "notes.txt"})
    fs::copy_file(test::asset("demos/letter_a.csv"), dir / "captures" / f);
  std::ofstream(dir / "m.json") << "{\"scene\": \"" << kLetter
                                << "\", \"vary\": {\"demonstration.file\": [\"captures/*.csv\"]}}";
  const BatchManifest m = load_batch_manifest((dir / "m.json").string());
  ASSERT_EQ(m.jobs.size(), 2u);
  EXPECT_EQ(m.jobs[0].name, "a");
  EXPECT_EQ(m.jobs[1].name, "b");
  EXPECT_EQ(m.jobs[0].values[0], "captures/a.csv");
  EXPECT_EQ(m.jobs[1].scene.demonstration.file,
            fs::absolute(dir / "captures" / "b.csv").lexically_normal().string());
  // The file's contents are part of the inputs.
  EXPECT_NE(m.jobs[0].inputs.find("fnv1a64:"), std::string::npos);

  std::ofstream(dir / "none.json")
      << "{\"scene\": \"" << kLetter << "\", \"vary\": {\"demonstration.file\": [\"x/*.c3d\"]}}";
  EXPECT_NE(error_of((dir / "none.json").string()).find("matches no file"), std::string::npos);
}

TEST(BatchManifest, SameStemsInOtherFoldersGetTheFolderInTheirName) {
  const fs::path dir = test::temp_path("stem_batch");
  fs::remove_all(dir);
  for (const char* d : {"s1", "s2"}) {
    fs::create_directories(dir / d);
    fs::copy_file(test::asset("demos/letter_a.csv"), dir / d / "take.csv");
  }
  std::ofstream(dir / "m.json") << "{\"scene\": \"" << kLetter
                                << "\", \"vary\": {\"demonstration.file\": [\"*/take.csv\"]}}";
  const BatchManifest m = load_batch_manifest((dir / "m.json").string());
  ASSERT_EQ(m.jobs.size(), 2u);
  EXPECT_EQ(m.jobs[0].name, "s1-take");
  EXPECT_EQ(m.jobs[1].name, "s2-take");
}

TEST(BatchManifest, SceneAsAVariedKey) {
  const std::string path = test::write_temp_file(
      "scenes.json", "{\"vary\": {\"scene\": [\"" + test::asset("scenes/golf_lwr4.json") +
                         "\", \"" + test::asset("scenes/golf_scara.json") +
                         "\"], \"weights.v1\": [1, 3]}}");
  const BatchManifest m = load_batch_manifest(path);
  ASSERT_EQ(m.jobs.size(), 4u);
  EXPECT_EQ(m.jobs[0].name, "golf_lwr4_v1-1");
  EXPECT_EQ(m.jobs[3].name, "golf_scara_v1-3");
  EXPECT_EQ(m.jobs[3].scene.name, "golf_scara");
}

TEST(BatchManifest, BadManifestsNameTheManifestTheJobAndThePath) {
  // An unknown key of the scene.
  std::string e = error_of(manifest("unknown.json", "\"weights.v9\": [1, 2]"));
  EXPECT_NE(e.find("unknown.json: job 0 (v9-1)"), std::string::npos) << e;
  EXPECT_NE(e.find("weights.v9: unknown key"), std::string::npos) << e;
  // A path into the scene that does not exist: the letter scene has one obstacle.
  e = error_of(manifest("absent.json", "\"obstacles.3.radius\": [0.1]"));
  EXPECT_NE(e.find("absent.json: job 0"), std::string::npos) << e;
  EXPECT_NE(e.find("obstacles.3: no such entry"), std::string::npos) << e;
  e = error_of(manifest("no_list.json", "\"via_points.0.time\": [0.1]"));
  EXPECT_NE(e.find("via_points"), std::string::npos) << e;
  e = error_of(manifest("scalar.json", "\"weights.w.x\": [1]"));
  EXPECT_NE(e.find("weights.w.x"), std::string::npos) << e;
  // A number that overflows a double (found by fuzzing: an exception nobody caught).
  e = error_of(manifest("overflow.json", "\"weights.v1\": [0.3, 1e999]"));
  EXPECT_NE(e.find("vary.weights.v1[1]: expected a finite number"), std::string::npos) << e;
  // An empty list, and a value of the wrong type.
  e = error_of(manifest("empty.json", "\"weights.v1\": []"));
  EXPECT_NE(e.find("empty.json: vary.\"weights.v1\": expected a non-empty list"), std::string::npos)
      << e;
  e = error_of(manifest("type.json", "\"weights.v1\": [1, \"lots\"]"));
  EXPECT_NE(e.find("type.json: job 1 (v1-lots): weights.v1: expected a number"), std::string::npos)
      << e;
  // A key of the manifest itself, a repeated value, a missing file.
  e = error_of(manifest("top.json", "\"weights.v1\": [1]", ", \"outt\": \"x\""));
  EXPECT_NE(e.find("top.json: outt: unknown key"), std::string::npos) << e;
  e = error_of(manifest("twice.json", "\"weights.v1\": [1, 1]"));
  EXPECT_NE(e.find("appears twice"), std::string::npos) << e;
  e = error_of(manifest("missing.json", "\"robot.urdf\": [\"nowhere.urdf\"]"));
  EXPECT_NE(e.find("missing.json: job 0 (nowhere): robot.urdf: no such file"), std::string::npos)
      << e;
}

TEST(BatchManifest, ShardsCoverEveryJobOnce) {
  for (int n = 1; n <= 5; ++n) {
    std::vector<int> seen(11, 0);
    for (int i = 0; i < n; ++i) {
      for (const int j : shard_jobs(11, i, n)) {
        EXPECT_EQ(j % n, i);
        ++seen[j];
      }
    }
    for (const int s : seen) EXPECT_EQ(s, 1);
  }
}

TEST(BatchSummary, CsvCellsRoundTrip) {
  const auto rows = parse_csv("a,b\n\"x, \"\"y\"\"\",\n", "t.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][0], "x, \"y\"");
  EXPECT_EQ(rows[1][1], "");
}

}  // namespace
}  // namespace isoemp
