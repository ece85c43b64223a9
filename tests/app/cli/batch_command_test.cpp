// isoemp batch end to end: resume and --force, a broken capture failing alone, a bad manifest,
// shards through GNU parallel + --collect equal to one run, a SIGKILL mid-batch, the Slurm
// script's shard arithmetic, the index page, and the shipped golf_robots manifest.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "render/png_image.h"
#include "support/cli_runner.h"
#include "support/test_paths.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using isoemp::test::read_text_file;
using isoemp::test::run_isoemp;

const std::string kLetter = isoemp::test::asset("scenes/letter_a_planar3r.json");
const std::string kFew = " --updates 2 --rollouts 4 --threads 1 ";

// A fresh folder holding `manifest.json` = {"scene": letter, "vary": {vary}, extra}.
std::string letter_batch(const std::string& name, const std::string& vary,
                         const std::string& extra = ", \"png\": false") {
  const fs::path dir = isoemp::test::temp_path(name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "manifest.json")
      << "{\"scene\": \"" << kLetter << "\", \"vary\": {" << vary << "}" << extra << "}";
  return dir.string();
}

std::vector<std::vector<std::string>> csv_rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream text(read_text_file(path));
  std::string line;
  while (std::getline(text, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  return std::find(header.begin(), header.end(), name) - header.begin();
}

// The result files of two runs of the same job are equal, wall times aside.
void expect_same_result(const fs::path& a, const fs::path& b) {
  for (const char* f : {"joints.csv", "trajectory.csv", "scene.json"})
    EXPECT_EQ(read_text_file((a / f).string()), read_text_file((b / f).string())) << a / f;
  auto sa = nlohmann::json::parse(read_text_file((a / "summary.json").string()));
  auto sb = nlohmann::json::parse(read_text_file((b / "summary.json").string()));
  sa.erase("seconds");
  sa["timing"].erase("solve_seconds");  // the timing's wall time too
  sb.erase("seconds");
  sb["timing"].erase("solve_seconds");
  EXPECT_EQ(sa.dump(), sb.dump()) << a;
  const auto drop_time = [](const std::string& text) {  // costs.csv's last column is wall time
    return std::regex_replace(text, std::regex(",[^,\n]*\n"), "\n");
  };
  EXPECT_EQ(drop_time(read_text_file((a / "costs.csv").string())),
            drop_time(read_text_file((b / "costs.csv").string())));
}

// summary.csv without its seconds column.
std::string table_without_seconds(const std::string& path) {
  auto rows = csv_rows(path);
  const size_t s = column(rows.at(0), "seconds");
  std::string out;
  for (auto& r : rows) {
    if (s < r.size()) r.erase(r.begin() + s);
    for (const auto& c : r) out += c + "|";
    out += "\n";
  }
  return out;
}

TEST(BatchCommand, RunsEveryJobWritesTheTablesResumesAndForces) {
  const std::string dir =
      letter_batch("batch_resume", "\"weights.v1\": [1, 10]", ", \"size\": \"160x120\"");
  const std::string out = dir + "/out";
  const std::string args = "batch " + dir + "/manifest.json --out " + out + kFew;
  std::string err, stdout_text;
  ASSERT_EQ(run_isoemp(args, &err, &stdout_text), 0) << err;
  EXPECT_NE(stdout_text.find("2 jobs: 2 ok, 0 failed, 0 skipped"), std::string::npos)
      << stdout_text;
  EXPECT_NE(stdout_text.find("batch overhead"), std::string::npos);
  // Plain lines when stderr is not a terminal.
  EXPECT_NE(err.find("job 2/2 v1-10: ok"), std::string::npos) << err;
  for (const char* job : {"v1-1", "v1-10"}) {
    for (const char* f : {"summary.json", "joints.csv", "trajectory.csv", "costs.csv", "scene.json",
                          "final.png", "batch_job.json"})
      EXPECT_TRUE(fs::exists(out + "/" + job + "/" + f)) << job << "/" << f;
  }
  // The job is what `isoemp run` makes of the same scene.
  const std::string v10 =
      isoemp::test::write_temp_file("batch_v10.json", read_text_file(out + "/v1-10/scene.json"));
  ASSERT_EQ(run_isoemp("run " + v10 + " --quiet --out " + dir + "/single"), 0);
  expect_same_result(out + "/v1-10", dir + "/single");

  const auto rows = csv_rows(out + "/summary.csv");
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<std::string> head = rows[0];
  std::vector<std::string> expected = {"job",   "weights.v1",    "status",
                                       "error", "initial_total", "result_total"};
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(head.at(i), expected[i]);
  for (const char* c : {"ik", "dissimilarity", "collision", "via_point", "mean_ik_error_m",
                        "max_ik_error_m", "executable", "seconds", "folder"})
    EXPECT_LT(column(head, c), head.size()) << c;
  EXPECT_EQ(head.back(), "folder");
  EXPECT_EQ(rows[2][column(head, "folder")], "v1-10");
  EXPECT_EQ(rows[2][column(head, "weights.v1")], "10");
  EXPECT_EQ(rows[2][column(head, "status")], "ok");
  const auto summary = nlohmann::json::parse(read_text_file(out + "/v1-10/summary.json"));
  const auto& result = summary.contains("result") ? summary["result"] : summary["final"];
  EXPECT_NEAR(std::stod(rows[2][column(head, "result_total")]), result["total"].get<double>(),
              1e-9 * std::abs(result["total"].get<double>()));

  // index.html: parsed, one row per job, each thumbnail a file linked to its folder.
  const std::string page = read_text_file(out + "/index.html");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("<script>"), std::string::npos);  // the sorting
  const std::regex row_re("<tr class=\"(\\w+)\">(.*?)</tr>");
  const std::regex cell_re("<td[^>]*>(.*?)</td>");
  const std::regex img_re("<a href=\"([^\"]+)\"><img src=\"([^\"]+)\"");
  int table_rows = 0;
  for (auto r = std::sregex_iterator(page.begin(), page.end(), row_re); r != std::sregex_iterator();
       ++r) {
    ++table_rows;
    const std::string cells = (*r)[2];
    EXPECT_EQ(std::distance(std::sregex_iterator(cells.begin(), cells.end(), cell_re),
                            std::sregex_iterator()),
              static_cast<long>(head.size() + 1));
    std::smatch img;
    ASSERT_TRUE(std::regex_search(cells, img, img_re)) << cells;
    EXPECT_TRUE(fs::is_directory(out + "/" + img[1].str())) << img[1];
    EXPECT_TRUE(fs::is_regular_file(out + "/" + img[2].str())) << img[2];
  }
  EXPECT_EQ(table_rows, 2);
  EXPECT_EQ(std::count(page.begin(), page.end(), '\n') > 0, true);
  const std::string th =
      page.substr(page.find("<thead>"), page.find("</thead>") - page.find("<thead>"));
  EXPECT_EQ(static_cast<size_t>(std::count(th.begin(), th.end(), '<') / 2 - 1), head.size() + 1);

  // Run again: both skipped; --force reruns both.
  ASSERT_EQ(run_isoemp(args, &err, &stdout_text), 0) << err;
  EXPECT_NE(stdout_text.find("0 ok, 0 failed, 2 skipped"), std::string::npos) << stdout_text;
  EXPECT_EQ(csv_rows(out + "/summary.csv")[1][column(head, "status")], "skipped");
  ASSERT_EQ(run_isoemp(args + " --force", &err, &stdout_text), 0) << err;
  EXPECT_NE(stdout_text.find("2 ok, 0 failed, 0 skipped"), std::string::npos) << stdout_text;
  // Other settings are other inputs: the jobs run again.
  ASSERT_EQ(run_isoemp("batch " + dir + "/manifest.json --out " + out +
                           " --updates 1 --rollouts 4 --threads 1",
                       &err, &stdout_text),
            0);
  EXPECT_NE(stdout_text.find("2 ok, 0 failed, 0 skipped"), std::string::npos) << stdout_text;
}

// Runs headless Chromium on `page` with `args` (--dump-dom, --screenshot=...); its stdout.
std::string chromium(const std::string& args, const std::string& page) {
  const std::string base = fs::absolute(page).parent_path() / "chromium";
  const std::string command = std::string(ISOEMP_CHROMIUM) +
                              " --headless --no-sandbox --disable-gpu --hide-scrollbars "
                              "--virtual-time-budget=5000 --user-data-dir=" +
                              base + "_profile " + args + " file://" + fs::absolute(page).string() +
                              " >" + base + "_out.txt 2>" + base + "_err.txt";
  EXPECT_EQ(std::system(command.c_str()), 0) << command << "\n"
                                             << read_text_file(base + "_err.txt");
  return read_text_file(base + "_out.txt");
}

// What a number shown to 4 significant digits may differ from its full value.
void expect_four_digits(const std::string& shown, const std::string& full) {
  const double v = std::stod(full);
  EXPECT_LE(std::abs(std::stod(shown) - v), 5e-4 * std::abs(v)) << shown << " for " << full;
  const std::string mantissa = shown.substr(0, shown.find('e'));
  const size_t first = mantissa.find_first_of("123456789");
  int digits = 0;
  for (size_t i = first; first != std::string::npos && i < mantissa.size(); ++i)
    digits += std::isdigit(static_cast<unsigned char>(mantissa[i])) != 0;
  // Trailing zeros of a whole number (12350) are places, not digits.
  if (mantissa.find('.') == std::string::npos) {
    for (size_t i = mantissa.size(); i > first + 1 && mantissa[i - 1] == '0'; --i) --digits;
  }
  EXPECT_LE(digits, 4) << shown;
}

// The page as a person opens it: headless Chromium, 1400 px wide. It renders; the DOM table
// has one row per job with the values rounded and the full value as tooltip; the verdict is
// in view without scrolling right; the header stays in view while scrolling down.
TEST(BatchCommand, IndexPageInHeadlessChromium) {
  ASSERT_STRNE(ISOEMP_CHROMIUM, "") << "chromium not found at configure time (scripts/setup.sh)";
  const std::string dir =
      letter_batch("batch_page", "\"shape.basis\": [5, 10, 20, 5000]",
                   ", \"size\": \"160x120\", \"set\": {\"limits.enabled\": true}");
  const std::string out = dir + "/out";
  const std::string args = "batch " + dir + "/manifest.json --out " + out + kFew;
  std::string err;
  ASSERT_EQ(run_isoemp(args, &err), 1) << err;  // basis 5000: more than the samples
  auto rows = csv_rows(out + "/summary.csv");
  ASSERT_EQ(rows.size(), 5u);
  const std::vector<std::string> head = rows[0];
  const std::string timed = rows[2][column(head, "folder")];
  // A result whose summary.json has a timing (as `run` writes it once it times the path).
  {
    auto summary = nlohmann::json::parse(read_text_file(out + "/" + timed + "/summary.json"));
    summary["timing"] = {{"duration_s", 1.23456789}, {"slowdown", 1.5}};
    std::ofstream(out + "/" + timed + "/summary.json") << summary.dump(2);
  }
  ASSERT_EQ(run_isoemp(args + " --collect", &err), 1) << err;  // the failed job again
  rows = csv_rows(out + "/summary.csv");
  EXPECT_EQ(rows[2][column(head, "duration_s")], "1.23456789");

  // A copy of the page that measures itself once loaded, into attributes of <body>.
  std::string page = read_text_file(out + "/index.html");
  page.insert(page.rfind("</body>"), R"(<script>
window.addEventListener('load', function() {
  var b = document.body, t = document.getElementById('jobs'), hs = t.tHead.rows[0].cells;
  for (var i = 0; i < hs.length; i++)
    if (hs[i].textContent === 'executable')
      b.setAttribute('data-executable-right', Math.ceil(hs[i].getBoundingClientRect().right));
  b.setAttribute('data-width', window.innerWidth);
  window.scrollTo(0, t.getBoundingClientRect().top + window.scrollY + 60);
  b.setAttribute('data-scrolled', Math.round(window.scrollY));
  b.setAttribute('data-table-top', Math.round(t.getBoundingClientRect().top));
  b.setAttribute('data-header-top', Math.round(hs[0].getBoundingClientRect().top));
});
</script>
)");
  std::ofstream(out + "/probe.html") << page;
  const std::string dom = chromium("--window-size=1400,400 --dump-dom", out + "/probe.html");
  const auto attribute = [&](const std::string& name) {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(dom, m, std::regex(name + "=\"(-?\\d+)\""))) << name;
    return m.empty() ? 0 : std::stoi(m[1]);
  };
  EXPECT_EQ(attribute("data-width"), 1400);
  EXPECT_LE(attribute("data-executable-right"), 1400);
  EXPECT_GT(attribute("data-scrolled"), 0);
  EXPECT_LT(attribute("data-table-top"), -50);  // the table went up past the window's top...
  EXPECT_EQ(attribute("data-header-top"), 0);   // ...and its header stayed

  // The table as the browser built it: one row per job; the values rounded, full in the title.
  const std::string body =
      dom.substr(dom.find("<tbody>"), dom.find("</tbody>") - dom.find("<tbody>"));
  const std::regex row_re("<tr class=\"(\\w+)\">(.*?)</tr>");
  const std::regex cell_re("<td([^>]*)>(.*?)</td>");
  const std::regex title_re("title=\"([^\"]*)\"");
  std::vector<std::string> th;
  const std::string thead =
      dom.substr(dom.find("<thead>"), dom.find("</thead>") - dom.find("<thead>"));
  const std::regex th_re("<th>(.*?)</th>");
  for (auto t = std::sregex_iterator(thead.begin(), thead.end(), th_re);
       t != std::sregex_iterator(); ++t)
    th.push_back((*t)[1]);
  ASSERT_EQ(th.size(), head.size() + 1);
  EXPECT_EQ(th[1], "executable");
  EXPECT_EQ(th[2], "result_total");
  EXPECT_EQ(th[3], "duration_s");
  const auto at = [&](const std::string& name) {
    return static_cast<size_t>(std::find(th.begin(), th.end(), name) - th.begin());
  };
  int job = 0, rounded = 0;
  for (auto r = std::sregex_iterator(body.begin(), body.end(), row_re); r != std::sregex_iterator();
       ++r, ++job) {
    const std::string row_text = (*r)[2];
    std::vector<std::pair<std::string, std::string>> cells;
    for (auto c = std::sregex_iterator(row_text.begin(), row_text.end(), cell_re);
         c != std::sregex_iterator(); ++c)
      cells.emplace_back((*c)[1], (*c)[2]);
    ASSERT_EQ(cells.size(), th.size()) << row_text;
    const std::vector<std::string>& csv = rows.at(job + 1);
    EXPECT_EQ(cells[at("job")].second, csv[0]);
    if ((*r)[1] != "ok") continue;  // the failed job's error has commas: csv_rows splits it
    EXPECT_EQ(cells[at("executable")].second, csv[column(head, "executable")]);
    for (const char* name :
         {"result_total", "initial_total", "mean_ik_error_m", "max_ik_error_m", "ik"}) {
      const std::string full = csv[column(head, name)];
      ASSERT_FALSE(full.empty()) << name;
      std::smatch title;
      ASSERT_TRUE(std::regex_search(cells[at(name)].first, title, title_re))
          << cells[at(name)].first;
      EXPECT_EQ(title[1], full) << name;
      expect_four_digits(cells[at(name)].second, full);
      rounded += cells[at(name)].second != full;
    }
    const std::string duration = cells[at("duration_s")].second;
    // Every result has a timing now; the test's own stands out by its value.
    if (csv[column(head, "folder")] == timed) {
      EXPECT_EQ(duration, "1.235") << job;
    } else if (!csv[column(head, "duration_s")].empty()) {
      EXPECT_NE(duration, "\u2014") << job;
    }
  }
  EXPECT_EQ(job, 4);
  EXPECT_GT(rounded, 0);  // ten-digit values were shortened

  // It renders: a 1400 x 900 picture with the thumbnails' colours in it.
  const std::string shot = out + "/page.png";
  chromium("--window-size=1400,900 --screenshot=" + shot, out + "/index.html");
  const isoemp::Image image = isoemp::read_png(shot);
  EXPECT_EQ(image.width, 1400);
  EXPECT_EQ(image.height, 900);
  std::set<uint32_t> colours;
  for (size_t i = 0; i + 3 < image.rgba.size(); i += 4)
    colours.insert(image.rgba[i] << 16 | image.rgba[i + 1] << 8 | image.rgba[i + 2]);
  EXPECT_GT(colours.size(), 50u);
}

TEST(BatchCommand, AChangedInputFileRerunsOnlyItsJobs) {
  const std::string dir = letter_batch("batch_hash", "\"demonstration.file\": [\"*.csv\"]");
  fs::copy_file(isoemp::test::asset("demos/letter_a.csv"), dir + "/a.csv");
  fs::copy_file(isoemp::test::asset("demos/letter_a.csv"), dir + "/b.csv");
  const std::string args = "batch " + dir + "/manifest.json --out " + dir + "/out" + kFew;
  std::string out;
  ASSERT_EQ(run_isoemp(args, nullptr, &out), 0);
  EXPECT_NE(out.find("2 ok"), std::string::npos) << out;
  std::ofstream(dir + "/b.csv", std::ios::app) << "# touched\n";  // same samples, other bytes
  ASSERT_EQ(run_isoemp(args, nullptr, &out), 0);
  EXPECT_NE(out.find("1 ok, 0 failed, 1 skipped"), std::string::npos) << out;
}

TEST(BatchCommand, ABrokenCaptureFailsOnlyItsJob) {
  const std::string dir = letter_batch("batch_broken",
                                       "\"demonstration.file\": [\"good.csv\", "
                                       "\"broken.csv\"]");
  fs::copy_file(isoemp::test::asset("demos/letter_a.csv"), dir + "/good.csv");
  std::ofstream(dir + "/broken.csv") << "t,x,y,z\n0,0.1,0.2,0\n0.01,0.1,oops,0\n";
  std::string err, out;
  EXPECT_EQ(run_isoemp("batch " + dir + "/manifest.json --out " + dir + "/out" + kFew, &err, &out),
            1);
  EXPECT_NE(err.find("job 1 broken failed: "), std::string::npos) << err;
  EXPECT_NE(err.find("broken.csv:3"), std::string::npos) << err;
  EXPECT_NE(out.find("1 ok, 1 failed, 0 skipped"), std::string::npos) << out;
  const auto rows = csv_rows(dir + "/out/summary.csv");
  ASSERT_EQ(rows.size(), 3u);
  const size_t status = column(rows[0], "status"), error = column(rows[0], "error");
  EXPECT_EQ(rows[1][status], "ok");
  EXPECT_EQ(rows[2][status], "failed");
  EXPECT_NE(rows[2][error].find("not a number"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/out/good/summary.json"));
  EXPECT_FALSE(fs::exists(dir + "/out/broken/summary.json"));
}

TEST(BatchCommand, ABadManifestStopsBeforeAnythingRuns) {
  const std::string dir =
      letter_batch("batch_bad", "\"weights.v1\": [1, 2], \"obstacles.2.radius\": [0.1]");
  std::string err;
  EXPECT_EQ(run_isoemp("batch " + dir + "/manifest.json --out " + dir + "/out", &err), 2);
  EXPECT_NE(err.find("manifest.json: job 0 (v1-1_radius-0.1): vary.\"obstacles.2.radius\": "
                     "obstacles.2: no such entry"),
            std::string::npos)
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1);
  EXPECT_FALSE(fs::exists(dir + "/out"));
  const std::string empty = letter_batch("batch_empty", "\"weights.v1\": []");
  EXPECT_EQ(run_isoemp("batch " + empty + "/manifest.json --list", &err), 2);
  EXPECT_NE(err.find("expected a non-empty list"), std::string::npos) << err;
  EXPECT_EQ(run_isoemp("batch " + empty + "/manifest.json --shard 3/3", &err), 2);
}

TEST(BatchCommand, ThreeShardsThroughGnuParallelThenCollectEqualOneRun) {
  const std::string dir =
      letter_batch("batch_shards", "\"weights.v1\": [1, 3], \"optimizer.seed\": [1, 2, 3]");
  const std::string manifest = dir + "/manifest.json";
  std::string err;
  ASSERT_EQ(run_isoemp("batch " + manifest + " --out " + dir + "/one --jobs 2" + kFew, &err), 0)
      << err;
  // The guide's recipe for one machine (docs/batch.md).
  const std::string command = "env -u DISPLAY parallel --halt now,fail=1 -j 3 " +
                              std::string(ISOEMP_CLI) + " batch " + manifest + " --out " + dir +
                              "/sharded --shard {}/3 --quiet" + kFew + " ::: 0 1 2 >" + dir +
                              "/parallel.txt 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text_file(dir + "/parallel.txt");
  for (int i = 0; i < 3; ++i) {
    const auto rows = csv_rows(dir + "/sharded/summary.shard-" + std::to_string(i) + "-of-3.csv");
    ASSERT_EQ(rows.size(), 3u);  // 6 jobs, 2 per shard: index % 3 == i
    EXPECT_EQ(std::stoi(rows[1][0]) % 3, i);
  }
  EXPECT_FALSE(fs::exists(dir + "/sharded/summary.csv"));
  std::string out;
  ASSERT_EQ(
      run_isoemp("batch " + manifest + " --out " + dir + "/sharded --collect" + kFew, &err, &out),
      0)
      << err;
  EXPECT_NE(out.find("6 jobs: 6 ok"), std::string::npos) << out;
  EXPECT_EQ(table_without_seconds(dir + "/one/summary.csv"),
            table_without_seconds(dir + "/sharded/summary.csv"));
  EXPECT_TRUE(fs::exists(dir + "/sharded/index.html"));
  int jobs = 0;
  for (const auto& entry : fs::directory_iterator(dir + "/one")) {
    if (!entry.is_directory()) continue;
    ++jobs;
    expect_same_result(entry.path(), dir + "/sharded/" + entry.path().filename().string());
  }
  EXPECT_EQ(jobs, 6);
}

TEST(BatchCommand, ResumesAfterSigkillMidBatch) {
  const std::string dir = letter_batch("batch_kill", "\"optimizer.seed\": [1, 2, 3, 4, 5, 6]");
  const std::string out = dir + "/out";
  const auto batch = [&](const std::string& folder) {
    return "batch " + dir + "/manifest.json --out " + folder +
           " --updates 12 --rollouts 6 --threads 1 --quiet";
  };
  const std::string args = batch(out);
  // Started directly (no shell) so that the kill reaches isoemp itself.
  std::vector<std::string> words = {ISOEMP_CLI};
  std::stringstream split(args);
  for (std::string w; split >> w;) words.push_back(w);
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, ISOEMP_CLI, nullptr, nullptr, argv.data(), environ), 0);
  // Kill it once the first job is complete and (most likely) the second is under way.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(out + "/seed-1/batch_job.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the batch ended before it could be killed";

  std::string list;
  ASSERT_EQ(run_isoemp(args + " --list", nullptr, &list), 0);
  EXPECT_NE(list.find("0 seed-1 done"), std::string::npos) << list;
  EXPECT_NE(list.find("5 seed-6 pending"), std::string::npos) << list;
  // Whatever was written is whole: every summary.json there parses.
  for (const auto& entry : fs::directory_iterator(out)) {
    const std::string s = entry.path().string() + "/summary.json";
    if (fs::exists(s)) {
      EXPECT_NO_THROW(nlohmann::json::parse(read_text_file(s))) << s;
    }
  }
  std::string stdout_text;
  ASSERT_EQ(run_isoemp(args, nullptr, &stdout_text), 0);
  const std::regex counts("(\\d+) ok, 0 failed, (\\d+) skipped");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(stdout_text, m, counts)) << stdout_text;
  EXPECT_GE(std::stoi(m[2]), 1);
  EXPECT_EQ(std::stoi(m[1]) + std::stoi(m[2]), 6);
  ASSERT_EQ(run_isoemp(args + " --list", nullptr, &list), 0);
  EXPECT_EQ(std::count(list.begin(), list.end(), '\n'), 6);
  EXPECT_EQ(list.find("pending"), std::string::npos) << list;
  for (const auto& entry : fs::recursive_directory_iterator(out))  // no temporary file left
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  // The killed job's redo equals an uninterrupted run of it.
  ASSERT_EQ(run_isoemp(batch(dir + "/clean")), 0);
  for (int seed = 1; seed <= 6; ++seed) {
    const std::string job = "/seed-" + std::to_string(seed);
    expect_same_result(out + job, dir + "/clean" + job);
  }
}

TEST(BatchCommand, ListsTheJobsOfAShard) {
  const std::string dir = letter_batch("batch_list", "\"weights.v1\": [1, 2, 3, 4, 5]");
  std::string out;
  ASSERT_EQ(run_isoemp("batch " + dir + "/manifest.json --list --shard 1/2", nullptr, &out), 0);
  EXPECT_EQ(out, "1 v1-2 pending weights.v1=2\n3 v1-4 pending weights.v1=4\n");
}

TEST(BatchCommand, SlurmScriptParsesAndItsShardsCoverEveryJobOnce) {
  const std::string script = fs::path(ISOEMP_SOURCE_DIR) / "examples/slurm_batch.sh";
  ASSERT_EQ(std::system(("bash -n " + script).c_str()), 0);
  const std::string dir = letter_batch("batch_slurm", "\"weights.v1\": [1, 2, 3, 4, 5, 6, 7]");
  // A stand-in sbatch that records how it was called.
  const std::string bin = dir + "/bin";
  fs::create_directories(bin);
  std::ofstream(bin + "/sbatch") << "#!/bin/sh\necho \"$@\" >> " << dir
                                 << "/sbatch.txt\necho 4242\n";
  fs::permissions(bin + "/sbatch", fs::perms::owner_all);
  const std::string env = "env -u DISPLAY PATH=" + bin + ":$PATH ISOEMP=" + ISOEMP_CLI + " ";
  const std::string manifest = dir + "/manifest.json";
  ASSERT_EQ(
      std::system((env + "bash " + script + " " + manifest + " 3 >" + dir + "/submit.txt").c_str()),
      0);
  const std::string calls = read_text_file(dir + "/sbatch.txt");
  EXPECT_NE(calls.find("--array=0-2 " + script + " --task " + manifest + " 3"), std::string::npos)
      << calls;
  EXPECT_NE(calls.find("--dependency=afterany:4242 " + script + " --collect " + manifest),
            std::string::npos)
      << calls;
  // Each array task runs its shard: listed here, together every job once.
  std::multiset<std::string> seen;
  for (int task = 0; task < 3; ++task) {
    const std::string listing = dir + "/task" + std::to_string(task) + ".txt";
    ASSERT_EQ(std::system((env + "SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " bash " + script +
                           " --task " + manifest + " 3 -- --list >" + listing)
                              .c_str()),
              0);
    std::stringstream lines(read_text_file(listing));
    for (std::string line; std::getline(lines, line);) {
      EXPECT_EQ(std::stoi(line) % 3, task) << line;
      seen.insert(line.substr(0, line.find(' ')));
    }
  }
  EXPECT_EQ(seen.size(), 7u);
  EXPECT_EQ(std::set<std::string>(seen.begin(), seen.end()).size(), 7u);
  // A task outside the array, and a bad manifest before anything is submitted.
  EXPECT_NE(std::system((env + "SLURM_ARRAY_TASK_ID=3 bash " + script + " --task " + manifest +
                         " 3 2>/dev/null")
                            .c_str()),
            0);
  std::ofstream(dir + "/bad.json") << "{\"scene\": \"nowhere.json\"}";
  EXPECT_NE(std::system((env + "bash " + script + " " + dir + "/bad.json 3 2>/dev/null").c_str()),
            0);
  EXPECT_EQ(std::count(calls.begin(), calls.end(), '\n'), 2);
}

TEST(BatchCommand, ShippedGolfRobotsManifestRuns) {
  const std::string out = isoemp::test::temp_path("golf_robots");
  fs::remove_all(out);
  std::string err, text;
  ASSERT_EQ(run_isoemp("batch " + isoemp::test::asset("batches/golf_robots.json") + " --out " +
                           out + " --updates 1 --rollouts 2 --threads 2",
                       &err, &text),
            0)
      << err;
  EXPECT_NE(text.find("9 jobs: 9 ok"), std::string::npos) << text;
  const auto rows = csv_rows(out + "/summary.csv");
  ASSERT_EQ(rows.size(), 10u);
  EXPECT_EQ(rows[0][1], "scene");
  EXPECT_EQ(rows[0][2], "weights.v1");
  EXPECT_EQ(rows[1].back(), "golf_lwr4_v1-0.3");
  EXPECT_EQ(rows[9].back(), "golf_scara_v1-3");
  EXPECT_TRUE(fs::exists(out + "/golf_irb140_v1-1/final.png"));
}

}  // namespace
