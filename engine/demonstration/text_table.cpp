#include "demonstration/text_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace isoemp {

std::vector<std::string> split_cells(const std::string& line, char separator) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, separator)) {
    const auto a = cell.find_first_not_of(" \t\r");
    const auto b = cell.find_last_not_of(" \t\r");
    cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == separator) cells.push_back("");
  return cells;
}

std::vector<std::string> split_blanks(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (stream >> cell) cells.push_back(cell);
  return cells;
}

bool parse_number(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (*end != '\0' || errno == ERANGE || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

bool is_missing(const std::string& text) {
  return text.empty() || text == "nan" || text == "NaN" || text == "NAN";
}

bool is_blank(const std::string& line) {
  return line.find_first_not_of(" \t\r") == std::string::npos;
}

}  // namespace isoemp
