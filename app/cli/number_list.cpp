#include "number_list.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "common/error.h"

namespace isoemp::cli {

std::vector<double> parse_number_list(const std::string& text, const std::string& option,
                                      int expected) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    const std::string trimmed =
        first == std::string::npos ? "" : item.substr(first, last - first + 1);
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(trimmed.c_str(), &end);
    if (trimmed.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value)) {
      throw Error(option + ": '" + trimmed + "' is not a number (expected a comma-separated list)");
    }
    values.push_back(value);
  }
  if (!text.empty() && text.back() == ',')
    throw Error(option + ": trailing comma in '" + text + "'");
  if (values.empty()) throw Error(option + ": expected a comma-separated list of numbers");
  if (expected > 0 && static_cast<int>(values.size()) != expected) {
    throw Error(option + ": expected " + std::to_string(expected) + " numbers, got " +
                std::to_string(values.size()));
  }
  return values;
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
          return "expected a finite number, got '" + text + "'";
        return "";
      },
      "FINITE");
}

}  // namespace isoemp::cli
