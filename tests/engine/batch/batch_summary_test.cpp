// The batch's tables: summary.csv keeps every value in full, index.html shows measured
// numbers to 4 significant digits with the full value as the tooltip, and the columns a
// reader looks for first next to the picture. (The page in a real browser:
// tests/app/cli/batch_command_test.cpp, BatchCommand.IndexPageInHeadlessChromium.)
#include "batch/batch_summary.h"

#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace isoemp {
namespace {

BatchManifest manifest() {
  BatchManifest m;
  m.path = "/tmp/golf.json";
  m.keys = {"optimizer.seed"};
  return m;
}

BatchRow row(int job, const std::string& seed) {
  BatchRow r;
  r.job = job;
  r.folder = "seed-" + seed;
  r.values = {seed};
  r.status = "ok";
  r.initial_total = "12345.678";
  r.result_total = "3553.925564";
  r.terms = {{"ik", "0.09415783089"}, {"collision", "0"}, {"limits", "1.5e-07"}};
  r.mean_ik_error_m = "-0.000123456";
  r.max_ik_error_m = "1234567890123";
  r.executable = "true";
  r.seconds = "2.345";
  return r;
}

// The cells of each body row as the page writes them: (attributes, text).
std::vector<std::vector<std::pair<std::string, std::string>>> body(const std::string& page) {
  std::vector<std::vector<std::pair<std::string, std::string>>> rows;
  const std::string tbody = page.substr(page.find("<tbody>"));
  const std::regex row_re("<tr class=\"\\w+\">(.*?)</tr>");
  const std::regex cell_re("<td([^>]*)>(.*?)</td>");
  for (auto r = std::sregex_iterator(tbody.begin(), tbody.end(), row_re);
       r != std::sregex_iterator(); ++r) {
    const std::string cells = (*r)[1];
    rows.emplace_back();
    for (auto c = std::sregex_iterator(cells.begin(), cells.end(), cell_re);
         c != std::sregex_iterator(); ++c)
      rows.back().emplace_back((*c)[1], (*c)[2]);
  }
  return rows;
}

std::vector<std::string> head(const std::string& page) {
  std::vector<std::string> names;
  const std::string thead = page.substr(page.find("<thead>"), page.find("</thead>"));
  const std::regex th_re("<th>(.*?)</th>");
  for (auto t = std::sregex_iterator(thead.begin(), thead.end(), th_re);
       t != std::sregex_iterator(); ++t)
    names.push_back((*t)[1]);
  return names;
}

TEST(BatchSummary, PageShowsFourDigitsWithTheFullValueAsTooltip) {
  BatchRow timed = row(0, "12345");
  timed.duration_s = "1.23456789";
  BatchRow failed = row(1, "7");
  failed.status = "failed";
  failed.error = "scene.json: shape.basis: expected at most 240 basis functions";
  failed.executable = failed.result_total = failed.initial_total = "";
  failed.terms.clear();
  failed.mean_ik_error_m = failed.max_ik_error_m = "";
  const std::vector<BatchRow> rows = {timed, row(2, "3"), failed};
  const std::string page = index_html(manifest(), rows);

  const std::vector<std::string> names = head(page);
  ASSERT_GE(names.size(), 5u);
  EXPECT_EQ(
      std::vector<std::string>(names.begin(), names.begin() + 5),
      (std::vector<std::string>{"picture", "executable", "result_total", "duration_s", "job"}));
  const auto at = [&](const std::string& name) {
    return static_cast<size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const auto cells = body(page);
  ASSERT_EQ(cells.size(), 3u);
  for (const auto& r : cells) ASSERT_EQ(r.size(), names.size());
  const auto& c = cells[0];
  const auto shown = [&](const std::string& name) { return c[at(name)].second; };
  const auto attributes = [&](const std::string& name) { return c[at(name)].first; };
  EXPECT_EQ(shown("result_total"), "3554");
  EXPECT_EQ(attributes("result_total"), " title=\"3553.925564\" data-v=\"3553.925564\"");
  EXPECT_EQ(shown("ik"), "0.09416");
  EXPECT_EQ(attributes("ik"), " title=\"0.09415783089\" data-v=\"0.09415783089\"");
  EXPECT_EQ(shown("initial_total"), "12350");  // plain digits, not 1.235e+04
  EXPECT_EQ(shown("collision"), "0");
  EXPECT_EQ(shown("limits"), "1.5e-07");
  EXPECT_EQ(shown("mean_ik_error_m"), "-0.0001235");
  EXPECT_EQ(shown("max_ik_error_m"), "1235000000000");
  EXPECT_EQ(shown("duration_s"), "1.235");
  EXPECT_EQ(attributes("duration_s"), " title=\"1.23456789\" data-v=\"1.23456789\"");
  EXPECT_EQ(shown("seconds"), "2.345");
  // The inputs and names as given: a seed of 12345 is no measurement to round.
  EXPECT_EQ(shown("optimizer.seed"), "12345");
  EXPECT_EQ(shown("job"), "0");
  EXPECT_EQ(shown("executable"), "true");
  EXPECT_EQ(attributes("executable"), " class=\"verdict-true\"");
  // No timing in the results: a dash.
  EXPECT_EQ(cells[1][at("duration_s")].second, "&mdash;");
  // A failed job: its error in full, its missing numbers empty.
  EXPECT_EQ(cells[2][at("error")].second, failed.error);
  EXPECT_EQ(cells[2][at("result_total")].second, "");
  EXPECT_EQ(names.back(), "error");
  EXPECT_NE(page.find("th{cursor:pointer;background:#eee;position:sticky;top:0"),
            std::string::npos);

  // summary.csv keeps the full values, duration_s among them.
  const std::string csv = summary_csv(manifest(), rows);
  EXPECT_NE(csv.find(",3553.925564,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0.09415783089,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",executable,duration_s,seconds,folder\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",true,1.23456789,2.345,seed-12345\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",true,,2.345,seed-3\n"), std::string::npos) << csv;
}

}  // namespace
}  // namespace isoemp
