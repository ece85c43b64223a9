#include "demonstration/csv_demonstration_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/error.h"

namespace isoemp {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) {
    const auto a = cell.find_first_not_of(" \t\r");
    const auto b = cell.find_last_not_of(" \t\r");
    cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

}  // namespace

Demonstration read_csv_demonstration(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open demonstration file");
  std::string line;
  int line_number = 0;
  // Header: skip blank lines and '#' comments.
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    header = split(line);
    break;
  }
  if (header.empty()) throw Error(path + ": empty file, expected a header row t,x,y,z");
  int column[4] = {-1, -1, -1, -1};
  const char* names[4] = {"t", "x", "y", "z"};
  for (int k = 0; k < 4; ++k) {
    for (size_t c = 0; c < header.size(); ++c) {
      if (header[c] == names[k]) column[k] = static_cast<int>(c);
    }
    if (column[k] < 0) {
      throw Error(path + ":" + std::to_string(line_number) + ": header has no column '" + names[k] +
                  "' (expected t,x,y,z)");
    }
  }
  std::vector<double> values[4];
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size()) {
      throw Error(path + ":" + std::to_string(line_number) + ": expected " +
                  std::to_string(header.size()) + " values, got " + std::to_string(cells.size()));
    }
    for (int k = 0; k < 4; ++k) {
      const std::string& text = cells[column[k]];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
        throw Error(path + ":" + std::to_string(line_number) + ": column '" + names[k] + "': '" +
                    text + "' is not a number");
      }
      values[k].push_back(v);
    }
  }
  const int T = static_cast<int>(values[0].size());
  if (T < 2) throw Error(path + ": expected at least 2 samples, got " + std::to_string(T));
  Demonstration demo;
  demo.source = path;
  demo.t.resize(T);
  demo.position.resize(T, 3);
  for (int i = 0; i < T; ++i) {
    demo.t[i] = values[0][i] - values[0][0];
    for (int k = 0; k < 3; ++k) demo.position(i, k) = values[k + 1][i];
  }
  const double dt = demo.dt();
  for (int i = 1; i < T; ++i) {
    const double step = demo.t[i] - demo.t[i - 1];
    if (!(step > 0.0) || std::abs(step - dt) > 0.01 * dt) {
      throw Error(path + ": sample " + std::to_string(i + 1) +
                  ": times must rise in uniform steps (mean step " + std::to_string(dt) +
                  " s, this one " + std::to_string(step) + " s)");
    }
  }
  return demo;
}

}  // namespace isoemp
