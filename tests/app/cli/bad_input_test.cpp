// The bad-input table of docs/reliability.md, row by row, end to end through the CLI.
// Every row must end with exit status 2 and one line on stderr, write nothing and leave an
// existing results folder untouched. Each case runs in a fresh folder holding its fixtures;
// the whole folder is compared before and after the run.
//
// ISOEMP_PRINT_BAD_INPUT_TABLE=1 build/tests/bad_input_test --gtest_filter=*Table* prints the
// table's rows as isoemp answers them today (paths shortened to the fixture names).
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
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

// A fresh folder for one case, with an existing results folder `out/` inside.
struct Fixture {
  std::string dir;

  std::string path(const std::string& name) const { return dir + "/" + name; }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
  // The letter scene with absolute paths, changed by `edit`, as scene.json.
  std::string scene(const std::function<void(json&)>& edit = {}) const {
    json s = json::parse(read_text_file(asset("scenes/letter_a_planar3r.json")));
    s["robot"]["urdf"] = asset("robots/planar3r.urdf");
    s["demonstration"]["file"] = asset("demos/letter_a.csv");
    if (edit) edit(s);
    return write("scene.json", s.dump(1));
  }
  // scene.json whose demonstration is `name` holding `text`.
  std::string scene_with_demo(const std::string& name, const std::string& text) const {
    const std::string demo = write(name, text);
    return scene([&](json& s) { s["demonstration"] = {{"file", demo}}; });
  }
  // scene.json whose robot is robot.urdf holding `text`.
  std::string scene_with_urdf(const std::string& text) const {
    const std::string urdf = write("robot.urdf", text);
    return scene([&](json& s) { s["robot"]["urdf"] = urdf; });
  }
  std::string run(const std::string& scene_path, const std::string& extra = "") const {
    return "run " + scene_path + " --quiet --out " + path("out") + (extra.empty() ? "" : " ") +
           extra;
  }
};

struct Case {
  std::string id;      // the row's first cell in docs/reliability.md
  std::string expect;  // a part of the one line isoemp prints, also in the guide's row
  std::function<std::string(const Fixture&)> args;
};

const std::string kPlanarUrdfJoint =
    R"(<robot name="r"><link name="a"/><link name="b"/>
<joint name="j" type="revolute"><parent link="a"/><child link="b"/>
<axis xyz="0 0 1"/>LIMIT</joint></robot>)";

std::string urdf_with_limit(const std::string& limit) {
  std::string text = kPlanarUrdfJoint;
  return text.replace(text.find("LIMIT"), 5, limit);
}

// The command line of a scene whose obstacle is a mesh read from a fuzzing regression input
// (byte 0 of which chose the format), written as `name`.
std::string mesh_regression_scene(const Fixture& f, const std::string& input,
                                  const std::string& name) {
  const std::string bytes = read_text_file(std::string(ISOEMP_FUZZ_REGRESSIONS) + "/mesh/" + input);
  const std::string mesh = f.write(name, bytes.substr(1));
  return f.run(f.scene([&](json& s) { s["obstacles"] = {{{"type", "mesh"}, {"file", mesh}}}; }));
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      // Scenes.
      {"S01", "cannot open scene file",
       [](const Fixture& f) { return f.run(f.path("missing.json")); }},
      {"S02", "not valid JSON", [](const Fixture& f) { return f.run(f.write("scene.json", "{")); }},
      {"S03", "weights.w: expected a finite number",
       [](const Fixture& f) {
         std::string text = read_text_file(f.scene());
         text.replace(text.find("\"w\": 100"), 8, "\"w\": 1e999");
         return f.run(f.write("scene.json", text));
       }},
      {"S04", "location.xyz[1]: expected a finite number",
       [](const Fixture& f) {
         std::string text = read_text_file(f.scene());
         const auto at = text.find("0.35");
         text.replace(at, 4, "-1e400");
         return f.run(f.write("scene.json", text));
       }},
      {"S05", "wieghts: unknown key",
       [](const Fixture& f) {
         return f.run(f.scene([](json& s) { s["wieghts"] = json::object(); }));
       }},
      {"S06", "weights.w: expected a number >= 0",
       [](const Fixture& f) { return f.run(f.scene([](json& s) { s["weights"]["w"] = -1; })); }},
      {"S07", "weights.v1: expected a number >= 0, got \"1\"",
       [](const Fixture& f) { return f.run(f.scene([](json& s) { s["weights"]["v1"] = "1"; })); }},
      {"S08", "robot: missing (required)",
       [](const Fixture& f) { return f.run(f.scene([](json& s) { s.erase("robot"); })); }},
      {"S09", "shape.basis: expected an integer in [1, 10000]",
       [](const Fixture& f) { return f.run(f.scene([](json& s) { s["shape"]["basis"] = 0; })); }},
      {"S10", "shape.basis: expected at most 240 basis functions",
       [](const Fixture& f) { return f.run(f.scene([](json& s) { s["shape"]["basis"] = 241; })); }},
      {"S11", "optimizer.method: expected \"reps\", \"pi2\" or \"cma-es\"",
       [](const Fixture& f) {
         return f.run(f.scene([](json& s) { s["optimizer"]["method"] = "cmaes!"; }));
       }},
      {"S12", "ik.q0: expected 3 joint values",
       [](const Fixture& f) { return f.run(f.scene([](json& s) {
                                s["ik"]["q0"] = {0, 0};
                              })); }},
      {"S13", "obstacles[0].type: expected \"sphere\"",
       [](const Fixture& f) {
         return f.run(f.scene([](json& s) { s["obstacles"][0]["type"] = "cone"; }));
       }},
      {"S14", "obstacles[0].radius: expected a number >= 1e-09",
       [](const Fixture& f) {
         return f.run(f.scene([](json& s) { s["obstacles"][0]["radius"] = 0; }));
       }},
      {"S15", "via_points[0].time: expected a time within the",
       [](const Fixture& f) {
         return f.run(f.scene([](json& s) {
           s["via_points"] = {{{"time", 99.0}, {"position", {0.9, 0.3, 0.0}}}};
         }));
       }},
      {"S16", "demonstration.trim: expected an end after the start",
       [](const Fixture& f) {
         return f.run(f.scene([](json& s) {
           s["demonstration"]["trim"] = {{"start", 1.0}, {"end", 0.5}};
         }));
       }},
      {"S17", "demonstration.smooth: expected an odd window",
       [](const Fixture& f) {
         return f.run(f.scene([](json& s) { s["demonstration"]["smooth"] = 4; }));
       }},
      {"S18", "optimizer.seed: expected an integer >= 0",
       [](const Fixture& f) {
         return f.run(f.scene([](json& s) { s["optimizer"]["seed"] = -3; }));
       }},
      // Limits against memory exhaustion.
      {"L01", "samples after resampling (at most 1000000 allowed)",
       [](const Fixture& f) {
         return f.run(f.scene([](json& s) {
           s["demonstration"]["resample"] = {{"samples", 2000000}};
         }));
       }},
      {"L02", "Hz gives",
       [](const Fixture& f) {
         return f.run(f.scene([](json& s) { s["demonstration"]["resample"] = {{"rate", 1e12}}; }));
       }},
      {"L03", "shape.basis: basis N x samples T = 20000000 is above the limit of 10000000",
       [](const Fixture& f) {
         return f.run(f.scene([](json& s) {
           s["demonstration"]["resample"] = {{"samples", 1000000}};
         }));
       }},
      {"L04", "optimizer.rollouts: roll-outs x samples T = 24000000 is above the limit",
       [](const Fixture& f) { return f.run(f.scene(), "--rollouts 100000"); }},
      {"L05", "optimizer.updates: (updates + 1) x samples T = 240000240 is above the limit",
       [](const Fixture& f) { return f.run(f.scene(), "--updates 1000000"); }},
      {"L06", "--size: 5000x5000 is 25000000 pixels, above the limit of 16777216",
       [](const Fixture& f) { return f.run(f.scene(), "--png --size 5000x5000"); }},
      {"L07", "--size: expected WIDTHxHEIGHT",
       [](const Fixture& f) { return f.run(f.scene(), "--png --size 100000x10"); }},
      // Output targets, checked before the search.
      {"O01", "expected a results folder, but it is a file",
       [](const Fixture& f) {
         return "run " + f.scene() + " --quiet --out " + f.write("taken", "a file\n");
       }},
      {"O02", "cannot create the results folder",
       [](const Fixture& f) { return "run " + f.scene() + " --quiet --out /proc/isoemp/results"; }},
      {"O03", "cannot write into folder /proc/self",
       [](const Fixture& f) { return "run " + f.scene() + " --quiet --out /proc/self"; }},
      {"O04", "taken is a file, expected a folder",
       [](const Fixture& f) {
         return "render " + f.scene() + " --png " + f.write("taken", "a file\n") + "/view.png";
       }},
      {"O05", "--png: cannot create folder /proc/isoemp",
       [](const Fixture& f) { return "render " + f.scene() + " --png /proc/isoemp/view.png"; }},
      {"O06", "is a folder, expected a file",
       [](const Fixture& f) { return "render " + f.scene() + " --png " + f.path("out"); }},
      {"O07", "--out: cannot write into folder /proc/self",
       [](const Fixture&) {
         return "import " + asset("demos/letter_a.csv") + " --out /proc/self/demo.csv";
       }},
      // Robots.
      {"R01", "cannot open URDF file",
       [](const Fixture& f) {
         return f.run(f.scene([&](json& s) { s["robot"]["urdf"] = f.path("none.urdf"); }));
       }},
      {"R02", "not a valid URDF",
       [](const Fixture& f) { return f.run(f.scene_with_urdf("<robot")); }},
      {"R03", "unknown link 'hand'",
       [](const Fixture& f) {
         return f.run(f.scene([](json& s) { s["robot"]["tip_link"] = "hand"; }));
       }},
      {"R04", "does not specify limits",
       [](const Fixture& f) { return f.run(f.scene_with_urdf(urdf_with_limit(""))); }},
      {"R05", "has lower limit above upper limit",
       [](const Fixture& f) {
         return f.run(f.scene_with_urdf(
             urdf_with_limit(R"(<limit lower="1" upper="-1" effort="1" velocity="1"/>)")));
       }},
      {"R06", "lower value (nan) is not a valid float",
       [](const Fixture& f) {
         return f.run(f.scene_with_urdf(
             urdf_with_limit(R"(<limit lower="nan" upper="1" effort="1" velocity="1"/>)")));
       }},
      {"R07", "--q: 'nan' is not a number",
       [](const Fixture&) { return "fk " + asset("robots/planar3r.urdf") + " --q 0,nan,0"; }},
      {"R08", "the joints form a loop through link 'a'",
       [](const Fixture& f) {
         const std::string urdf =
             read_text_file(std::string(ISOEMP_FUZZ_REGRESSIONS) + "/urdf/loop_beside_root.urdf");
         return f.run(f.scene_with_urdf(urdf)) + "";
       }},
      // Demonstrations.
      {"D01", "cannot open demonstration file",
       [](const Fixture& f) {
         return f.run(f.scene([&](json& s) { s["demonstration"]["file"] = f.path("none.csv"); }));
       }},
      {"D02", "cannot tell the format",
       [](const Fixture& f) { return f.run(f.scene_with_demo("demo.txt", "t,x,y,z\n")); }},
      {"D03", "header has no column 'y'",
       [](const Fixture& f) { return f.run(f.scene_with_demo("demo.csv", "t,x,w\n0,0,0\n")); }},
      {"D04", "demo.csv:3",
       [](const Fixture& f) {
         return f.run(f.scene_with_demo("demo.csv", "t,x,y,z\n0,0,0,0\n0.1,inf,0,0\n"));
       }},
      {"D05", "times must rise in uniform steps",
       [](const Fixture& f) {
         return f.run(f.scene_with_demo("demo.csv", "t,x,y,z\n0,0,0,0\n0,0.1,0,0\n0,0.2,0,0\n"));
       }},
      {"D06", "at least 2",
       [](const Fixture& f) { return f.run(f.scene_with_demo("demo.csv", "t,x,y,z\n0,1,2,3\n")); }},
      {"D07", "demo.c3d: byte 0: truncated header",
       [](const Fixture& f) { return f.run(f.scene_with_demo("demo.c3d", "abc")); }},
      {"D08", "demo.trc:2: file ends before the header keys",
       [](const Fixture& f) { return f.run(f.scene_with_demo("demo.trc", "PathFileType\t4\n")); }},
      {"D09", "not a readable BVH file",
       [](const Fixture& f) { return f.run(f.scene_with_demo("demo.bvh", "HIERARCHY\nROOT\n")); }},
      {"D10", "a gap of",
       [](const Fixture& f) {
         std::string csv = "t,x,y,z\n";
         for (int i = 0; i < 100; ++i)
           csv += std::to_string(i * 0.01) + (i > 10 && i < 60 ? ",,," : ",0,0,0") + "\n";
         return f.run(f.scene_with_demo("demo.csv", csv));
       }},
      {"D11", "header NumMarkers: expected a whole number in [0, 1e9], got '242949672971'",
       [](const Fixture& f) {
         // Found by fuzzing: the count overflowed its conversion to int.
         return f.run(
             f.scene_with_demo("demo.trc", read_text_file(std::string(ISOEMP_FUZZ_REGRESSIONS) +
                                                          "/trc/numframes_overflows_int.trc")));
       }},
      {"D12", "demo.bvh:5: BVH 'Frames:' expects a whole count, got '-90'",
       [](const Fixture& f) {
         // Found by fuzzing: assimp read it as about 4e9 frames and worked for seconds.
         return f.run(
             f.scene_with_demo("demo.bvh", read_text_file(std::string(ISOEMP_FUZZ_REGRESSIONS) +
                                                          "/bvh/frames-negative-count.bvh")));
       }},
      // Meshes.
      {"M01", "cannot read mesh",
       [](const Fixture& f) {
         return f.run(f.scene([&](json& s) {
           s["obstacles"] = {{{"type", "mesh"}, {"file", f.path("none.stl")}}};
         }));
       }},
      {"M02", "mesh.obj",
       [](const Fixture& f) {
         const std::string mesh = f.write("mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n");
         return f.run(f.scene([&](json& s) {
           s["obstacles"] = {{{"type", "mesh"}, {"file", mesh}}};
         }));
       }},
      {"M03", "mesh.off: not a supported mesh format",
       [](const Fixture& f) {
         // Found by fuzzing: assimp aborted the process on this OFF file (and read out of bounds
         // on another): OFF is not handed over.
         return mesh_regression_scene(f, "off_face_beyond_vertices", "mesh.off");
       }},
      {"M04", "mesh.dae:8: COLLADA <p> index list: expected whole numbers, got '/'",
       [](const Fixture& f) {
         // Found by fuzzing: assimp's COLLADA reader allocated until memory ran out.
         return mesh_regression_scene(f, "collada_index_list_slashes", "mesh.dae");
       }},
      {"M05", "COLLADA <float_array> holds 9 values, its count says 0",
       [](const Fixture& f) {
         // Found by fuzzing: assimp's COLLADA reader crashed on the array shorter than said.
         return mesh_regression_scene(f, "collada_array_shorter_than_accessor", "mesh.dae");
       }},
      {"M06", "mesh.ply: PLY element 'vertex': 42949672953 of them cannot fit in a 198-byte file",
       [](const Fixture& f) {
         // Found by fuzzing: assimp's PLY reader asked for 48 GB before reading a vertex.
         return mesh_regression_scene(f, "ply_count_beyond_file", "mesh.ply");
       }},
      // Command lines.
      {"C01", "unknown command 'rnu'", [](const Fixture&) { return std::string("rnu"); }},
      {"C02", "--rollouts: Value 1 not in range",
       [](const Fixture& f) { return f.run(f.scene(), "--rollouts 1"); }},
      {"C03", "Could not convert: --seed = minus-one",
       [](const Fixture& f) { return f.run(f.scene(), "--seed minus-one"); }},
      {"C04", "--position: '1e999' is not a number",
       [](const Fixture&) {
         return "ik " + asset("robots/planar3r.urdf") + " --position 1e999,0,0";
       }},
      {"C07", "--time: expected a finite number, got 'inf'",
       [](const Fixture& f) {
         return "render " + f.scene() + " --time inf --png " + f.path("view.png");
       }},
      {"C08", "--tolerance: expected a finite number, got 'nan'",
       [](const Fixture&) {
         return "ik " + asset("robots/planar3r.urdf") + " --position 1,0,0 --tolerance nan";
       }},
      {"C05", "--trim: expected 0 <= a < b",
       [](const Fixture& f) {
         return "import " + asset("demos/letter_a.csv") + " --trim 2,1 --out " + f.path("d.csv");
       }},
      {"C06", "5000000 samples after resampling (at most 1000000 allowed)",
       [](const Fixture& f) {
         return "import " + asset("demos/letter_a.csv") + " --resample 5000000 --out " +
                f.path("d.csv");
       }},
  };
  return all;
}

// Every file under `dir` with its contents.
std::map<std::string, std::string> contents(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    files[fs::relative(e.path(), dir).string()] =
        e.is_regular_file() ? read_text_file(e.path().string()) : "<folder>";
  }
  return files;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.id; }

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsWithOneLineAndWritesNothing) {
  const Case& c = GetParam();
  Fixture f{isoemp::test::temp_path("bad_input_" + c.id)};
  fs::remove_all(f.dir);
  fs::create_directories(f.path("out"));
  f.write("out/summary.json", "{\"from\": \"an earlier run\"}\n");
  f.write("out/joints.csv", "t,joint_1\n0,0\n");
  const std::string args = c.args(f);
  const auto before = contents(f.dir);
  std::string err, out;
  const int status = isoemp::test::run_isoemp(args, &err, &out);
  EXPECT_EQ(status, 2) << args << "\n" << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(err.rfind("isoemp: ", 0), 0u) << err;
  EXPECT_NE(err.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << err;
  EXPECT_EQ(err.find("internal error"), std::string::npos) << err;
  EXPECT_EQ(out, "");
  EXPECT_EQ(contents(f.dir), before) << "the case wrote or changed files: " << args;
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return info.param.id; });

// docs/reliability.md's table has a row for every case, holding the part of the message the case
// expects; and at least 40 rows.
TEST(BadInputTable, EveryReadmeRowIsACase) {
  if (std::getenv("ISOEMP_PRINT_BAD_INPUT_TABLE")) {
    for (const Case& c : cases()) {
      Fixture f{isoemp::test::temp_path("bad_input_print_" + c.id)};
      fs::remove_all(f.dir);
      fs::create_directories(f.path("out"));
      const std::string args = c.args(f);
      std::string err;
      const int status = isoemp::test::run_isoemp(args, &err);
      auto shorten = [&](std::string s) {
        for (const std::string& prefix : {f.dir + "/", std::string(ISOEMP_ASSETS_DIR) + "/"}) {
          for (auto at = s.find(prefix); at != std::string::npos; at = s.find(prefix))
            s.erase(at, prefix.size());
        }
        while (!s.empty() && s.back() == '\n') s.pop_back();
        for (auto at = s.find('|'); at != std::string::npos; at = s.find('|', at + 2))
          s.replace(at, 1, "\\|");
        return s;
      };
      std::cout << "| `" << c.id << "` | `isoemp " << shorten(args) << "` | " << shorten(err)
                << " | " << status << " |\n";
    }
  }
  const std::string guide =
      read_text_file(std::string(ISOEMP_ASSETS_DIR) + "/../docs/reliability.md");
  ASSERT_FALSE(guide.empty());
  std::map<std::string, std::string> rows;  // id -> the whole row
  std::istringstream lines(guide);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const auto end = line.find('`', 3);
    const std::string id = line.substr(3, end - 3);
    if (id.size() == 3 && std::isupper(static_cast<unsigned char>(id[0])) &&
        std::isdigit(static_cast<unsigned char>(id[1])))
      rows[id] = line;
  }
  EXPECT_GE(rows.size(), 40u);
  std::set<std::string> ids;
  for (const Case& c : cases()) {
    ids.insert(c.id);
    ASSERT_TRUE(rows.count(c.id)) << "docs/reliability.md has no row `" << c.id << "`";
    EXPECT_NE(rows[c.id].find(c.expect), std::string::npos)
        << "docs/reliability.md row " << c.id << " does not say '" << c.expect << "'";
  }
  for (const auto& [id, row] : rows)
    EXPECT_TRUE(ids.count(id)) << "no test for docs/reliability.md row " << id;
}

}  // namespace
