#include "batch/batch_summary.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "batch/job_record.h"
#include "common/error.h"
#include "common/text_file.h"

namespace isoemp {
namespace {

using json = nlohmann::json;

std::string number_text(const json& v) {
  if (!v.is_number()) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v.get<double>());
  return buffer;
}

std::string csv_cell(const std::string& text) {
  std::string flat = text;
  for (char& c : flat) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  if (flat.find_first_of(",\"") == std::string::npos) return flat;
  std::string quoted = "\"";
  for (const char c : flat) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string html(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Percent-encodes what a relative URL may not hold as it is.
std::string url(const std::string& path) {
  std::string out;
  for (const unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '-' || c == '_' || c == '+') {
      out += static_cast<char>(c);
    } else {
      char buffer[4];
      std::snprintf(buffer, sizeof buffer, "%%%02X", c);
      out += buffer;
    }
  }
  return out;
}

// Header and cells of the table, the same for the CSV and the page.
std::vector<std::string> term_names(const std::vector<BatchRow>& rows) {
  std::vector<std::string> names;
  for (const BatchRow& r : rows) {
    for (const auto& [name, value] : r.terms) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

std::vector<std::string> header(const BatchManifest& m, const std::vector<std::string>& terms) {
  std::vector<std::string> h = {"job"};
  for (const std::string& k : m.keys) h.push_back(k);
  for (const char* c : {"status", "error", "initial_total", "result_total"}) h.push_back(c);
  for (const std::string& t : terms) h.push_back(t);
  for (const char* c :
       {"mean_ik_error_m", "max_ik_error_m", "executable", "duration_s", "seconds", "folder"})
    h.push_back(c);
  return h;
}

std::vector<std::string> cells(const BatchRow& r, const std::vector<std::string>& terms) {
  std::vector<std::string> c = {std::to_string(r.job)};
  for (const std::string& v : r.values) c.push_back(v);
  for (const std::string* s : {&r.status, &r.error, &r.initial_total, &r.result_total})
    c.push_back(*s);
  for (const std::string& t : terms) {
    std::string value;
    for (const auto& [name, v] : r.terms) {
      if (name == t) value = v;
    }
    c.push_back(value);
  }
  for (const std::string* s :
       {&r.mean_ik_error_m, &r.max_ik_error_m, &r.executable, &r.duration_s, &r.seconds, &r.folder})
    c.push_back(*s);
  return c;
}

// The page's columns, as indices into header(): what a reader looks for first (the verdict,
// the cost, the duration) next to the picture, then the rest in the CSV's order, the error
// (long text, of failed jobs only) last.
std::vector<size_t> page_order(const std::vector<std::string>& head) {
  const auto index = [&](const char* name) {
    return static_cast<size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  std::vector<size_t> order;
  for (const char* first : {"executable", "result_total", "duration_s"})
    order.push_back(index(first));
  for (size_t i = 0; i < head.size(); ++i) {
    if (std::find(order.begin(), order.end(), i) == order.end() && i != index("error")) {
      order.push_back(i);
    }
  }
  order.push_back(index("error"));
  return order;
}

// Whether a column holds measured numbers (shown rounded): not the job's inputs or names.
bool measured(const std::string& column, const BatchManifest& m) {
  for (const char* c : {"job", "status", "error", "executable", "folder"}) {
    if (column == c) return false;
  }
  return std::find(m.keys.begin(), m.keys.end(), column) == m.keys.end();
}

// `text` as a number to 4 significant digits, for reading; "" when it is no number. Plain
// digits up to 10^15 (12350, not 1.235e+04), exponents for the rest.
std::string four_digits(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  if (std::abs(v) >= 1e4 && std::abs(v) < 1e15) {
    std::snprintf(buffer, sizeof buffer, "%.0f", std::strtod(buffer, nullptr));
  }
  return buffer;
}

}  // namespace

BatchRow job_row_without_result(const BatchJob& job, const std::string& status,
                                const std::string& error, double seconds) {
  BatchRow r;
  r.job = job.index;
  r.folder = job.name;
  r.values = job.values;
  r.status = status;
  r.error = error;
  if (seconds > 0) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3f", seconds);
    r.seconds = buffer;
  }
  return r;
}

BatchRow job_row(const std::string& out, const BatchJob& job, const std::string& status) {
  const std::string folder = out + "/" + job.name;
  const std::optional<JobRecord> record = read_job_record(folder);
  BatchRow r = job_row_without_result(job, status, "", record ? record->seconds : 0.0);
  const std::optional<std::string> text = read_file_text_if_present(folder + "/summary.json");
  const json s = text ? json::parse(*text, nullptr, false) : json();
  if (!text || s.is_discarded() || !s.is_object()) {
    r.status = "failed";
    r.error = folder + "/summary.json: missing or not readable";
    return r;
  }
  // The delivered result's breakdown; "final" in results written before it existed.
  const json& result = s.contains("result") && s["result"].is_object() ? s["result"]
                       : s.contains("final")                           ? s["final"]
                                                                       : json::object();
  if (s.contains("initial") && s["initial"].is_object())
    r.initial_total = number_text(s["initial"].value("total", json()));
  for (const auto& [name, value] : result.items()) {
    if (name == "total") {
      r.result_total = number_text(value);
    } else if (value.is_number()) {
      r.terms.emplace_back(name, number_text(value));
    }
  }
  r.mean_ik_error_m = number_text(s.value("mean_ik_error_m", json()));
  r.max_ik_error_m = number_text(s.value("max_ik_error_m", json()));
  if (s.contains("limits") && s["limits"].is_object() && s["limits"].contains("executable") &&
      s["limits"]["executable"].is_boolean()) {
    r.executable = s["limits"]["executable"].get<bool>() ? "true" : "false";
  }
  if (s.contains("timing") && s["timing"].is_object()) {
    r.duration_s = number_text(s["timing"].value("duration_s", json()));
  }
  std::error_code ec;
  r.picture = std::filesystem::is_regular_file(folder + "/final.png", ec);
  return r;
}

std::string summary_csv(const BatchManifest& m, const std::vector<BatchRow>& rows) {
  const std::vector<std::string> terms = term_names(rows);
  std::string out;
  const auto line = [&](const std::vector<std::string>& c) {
    for (size_t i = 0; i < c.size(); ++i) out += (i ? "," : "") + csv_cell(c[i]);
    out += "\n";
  };
  line(header(m, terms));
  for (const BatchRow& r : rows) line(cells(r, terms));
  return out;
}

std::string index_html(const BatchManifest& m, const std::vector<BatchRow>& rows) {
  const std::vector<std::string> terms = term_names(rows);
  int ok = 0, failed = 0, skipped = 0, missing = 0;
  for (const BatchRow& r : rows) {
    ok += r.status == "ok";
    failed += r.status == "failed";
    skipped += r.status == "skipped";
    missing += r.status == "missing";
  }
  const std::string title = std::filesystem::path(m.path).filename().string();
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n<title>isoemp "
       "batch "
    << html(title) << "</title>\n<style>\n"
    << "body{font-family:sans-serif;margin:1em}table{border-collapse:collapse}"
       "th,td{border:1px solid #ccc;padding:2px 6px;text-align:right;font-size:90%}"
       "th{cursor:pointer;background:#eee;position:sticky;top:0;z-index:1;text-align:center}"
       "td.text{text-align:left}td.error{max-width:30em}td.verdict-false{color:#b00;"
       "font-weight:bold}td.none{text-align:center;color:#888}"
       "tr.failed td,tr.missing td{background:#fdd}img{display:block;width:160px}\n"
    << "</style>\n</head>\n<body>\n<h1>isoemp batch " << html(title) << "</h1>\n<p>" << rows.size()
    << " jobs: " << ok << " ok, " << failed << " failed, " << skipped << " skipped"
    << (missing ? ", " + std::to_string(missing) + " missing" : "")
    << ". Numbers to 4 significant digits: hover one for its full value (summary.csv has them "
       "all). Click a column to sort; click a picture to open the job's folder.</p>\n"
    << "<table id=\"jobs\">\n<thead>\n<tr><th>picture</th>";
  const std::vector<std::string> head = header(m, terms);
  const std::vector<size_t> order = page_order(head);
  for (const size_t i : order) h << "<th>" << html(head[i]) << "</th>";
  h << "</tr>\n</thead>\n<tbody>\n";
  for (const BatchRow& r : rows) {
    const std::string href = url(r.folder) + "/";
    h << "<tr class=\"" << html(r.status) << "\"><td>";
    if (r.picture && r.status != "failed") {
      h << "<a href=\"" << href << "\"><img src=\"" << url(r.folder) << "/final.png\" alt=\""
        << html(r.folder) << "\" loading=\"lazy\"/></a>";
    }
    h << "</td>";
    const std::vector<std::string> c = cells(r, terms);
    for (const size_t i : order) {
      const std::string& column = head[i];
      const std::string rounded = measured(column, m) ? four_digits(c[i]) : "";
      if (column == "folder") {
        h << "<td class=\"text\"><a href=\"" << href << "\">" << html(c[i]) << "</a></td>";
      } else if (!rounded.empty()) {  // sorted by the full value, shown rounded
        h << "<td title=\"" << html(c[i]) << "\" data-v=\"" << html(c[i]) << "\">" << rounded
          << "</td>";
      } else if (column == "duration_s" && c[i].empty()) {
        h << "<td class=\"none\" data-v=\"\">&mdash;</td>";
      } else {
        const bool numeric = !four_digits(c[i]).empty();
        const std::string cls = column == "executable"    ? "verdict-" + c[i]
                                : column == "error"       ? "text error"
                                : numeric || c[i].empty() ? ""
                                                          : "text";
        h << "<td" << (cls.empty() ? "" : " class=\"" + html(cls) + "\"") << ">" << html(c[i])
          << "</td>";
      }
    }
    h << "</tr>\n";
  }
  h << "</tbody>\n</table>\n<script>\n"
    << "// Sort by a column on click (numbers as numbers by their full value, data-v, empty\n"
       "// cells last); again to reverse.\n"
       "(function(){var t=document.getElementById('jobs');var hs=t.tHead.rows[0].cells;\n"
       "function v(e){var d=e.getAttribute('data-v');return d===null?e.textContent:d;}\n"
       "for(var i=0;i<hs.length;i++){(function(c){var up=true;hs[c].onclick=function(){\n"
       "var b=t.tBodies[0];var rs=Array.prototype.slice.call(b.rows);\n"
       "rs.sort(function(x,y){var a=v(x.cells[c]),d=v(y.cells[c]);\n"
       "if(a===''||d==='')return (a==='')-(d==='');var p=parseFloat(a),q=parseFloat(d);\n"
       "var r=(!isNaN(p)&&!isNaN(q)&&isFinite(a)&&isFinite(d))?p-q:a.localeCompare(d);\n"
       "return up?r:-r;});up=!up;rs.forEach(function(r){b.appendChild(r);});};})(i);}})();\n"
    << "</script>\n</body>\n</html>\n";
  return h.str();
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text, const std::string& where) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, any = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
      any = true;
    } else if (c == '\n') {
      row.push_back(cell);
      rows.push_back(row);
      row.clear();
      cell.clear();
      any = false;
    } else if (c != '\r') {
      cell += c;
      any = true;
    }
  }
  if (quoted) throw Error(where + ": a quoted cell is not closed");
  if (any) {
    row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace isoemp
