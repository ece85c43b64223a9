#include "demonstration/marker_selection.h"

#include <algorithm>
#include <cctype>

#include "common/error.h"

namespace isoemp {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

std::string label_list(const std::vector<std::string>& labels, size_t limit) {
  std::string text;
  for (size_t i = 0; i < labels.size() && i < limit; ++i) text += (i ? ", " : "") + labels[i];
  if (labels.size() > limit) text += ", ... (" + std::to_string(labels.size()) + " in all)";
  return text.empty() ? "none" : text;
}

std::vector<int> select_markers(const std::vector<std::string>& labels,
                                const std::vector<std::string>& wanted, const std::string& file) {
  if (wanted.empty()) {
    if (labels.size() == 1) return {0};
    throw Error(file + ": choose a marker (" + std::to_string(labels.size()) +
                " in the file: " + label_list(labels) + ")");
  }
  std::vector<int> chosen;
  for (const std::string& name : wanted) {
    int found = -1;
    for (size_t i = 0; i < labels.size() && found < 0; ++i) {
      if (labels[i] == name) found = static_cast<int>(i);
    }
    for (size_t i = 0; i < labels.size() && found < 0; ++i) {
      if (lower(labels[i]) == lower(name)) found = static_cast<int>(i);
    }
    if (found < 0) {
      throw Error(file + ": no marker '" + name + "' (the file has: " + label_list(labels) + ")");
    }
    chosen.push_back(found);
  }
  return chosen;
}

}  // namespace isoemp
