#include "demonstration/marker_selection.h"

#include <algorithm>
#include <cctype>

#include "common/error.h"

namespace isoemp {
namespace {

char fold(char c, bool ignore_case) {
  return ignore_case ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : c;
}

bool is_pattern(const std::string& name) { return name.find_first_of("*?") != std::string::npos; }

// Fewest edits (insert, delete, substitute) that make `text` match `pattern`, case ignored;
// '*' absorbs any run and '?' any one character for free.
size_t pattern_distance(const std::string& pattern, const std::string& text) {
  const size_t m = pattern.size(), n = text.size();
  std::vector<size_t> prev(n + 1), cur(n + 1);
  for (size_t j = 0; j <= n; ++j) prev[j] = j;
  for (size_t i = 1; i <= m; ++i) {
    const char p = pattern[i - 1];
    cur[0] = prev[0] + (p == '*' ? 0 : 1);
    for (size_t j = 1; j <= n; ++j) {
      if (p == '*') {
        cur[j] = std::min(prev[j], cur[j - 1]);
      } else {
        const bool same = p == '?' || fold(p, true) == fold(text[j - 1], true);
        cur[j] = std::min({prev[j - 1] + (same ? 0 : 1), prev[j] + 1, cur[j - 1] + 1});
      }
    }
    std::swap(prev, cur);
  }
  return prev[n];
}

std::string not_found(const std::vector<std::string>& labels, const std::string& name,
                      const std::string& file) {
  const std::vector<std::string> near = nearest_labels(labels, name);
  return file + ": " + (is_pattern(name) ? "no marker matches '" : "no marker '") + name + "' (" +
         (near.empty() ? "" : "nearest: " + label_list(near) + "; ") +
         "the file has: " + label_list(labels) + ")";
}

}  // namespace

bool glob_match(const std::string& pattern, const std::string& text, bool ignore_case) {
  // Greedy with one back-track point per '*': linear in practice, never exponential.
  size_t p = 0, t = 0, star = std::string::npos, resume = 0;
  while (t < text.size()) {
    if (p < pattern.size() &&
        (pattern[p] == '?' ||
         (pattern[p] != '*' && fold(pattern[p], ignore_case) == fold(text[t], ignore_case)))) {
      ++p;
      ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::vector<std::string> nearest_labels(const std::vector<std::string>& labels,
                                        const std::string& name, size_t limit) {
  size_t literal = 0;
  for (char c : name) literal += c != '*';
  const size_t allowed = std::max<size_t>(2, literal / 4);
  std::vector<std::pair<size_t, size_t>> ranked;  // distance, index
  for (size_t i = 0; i < labels.size(); ++i) {
    const size_t d = pattern_distance(name, labels[i]);
    if (d <= allowed) ranked.emplace_back(d, i);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (size_t k = 0; k < ranked.size() && k < limit; ++k) {
    if (ranked[k].first > ranked[0].first) break;  // only the nearest
    out.push_back(labels[ranked[k].second]);
  }
  return out;
}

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
  auto add = [&](size_t i) {
    if (std::find(chosen.begin(), chosen.end(), static_cast<int>(i)) == chosen.end()) {
      chosen.push_back(static_cast<int>(i));
    }
  };
  for (const std::string& name : wanted) {
    int found = -1;
    for (size_t i = 0; i < labels.size() && found < 0; ++i) {
      if (labels[i] == name) found = static_cast<int>(i);
    }
    for (size_t i = 0; i < labels.size() && found < 0 && !is_pattern(name); ++i) {
      if (pattern_distance(name, labels[i]) == 0) found = static_cast<int>(i);
    }
    if (found >= 0) {
      add(found);
      continue;
    }
    if (!is_pattern(name)) throw Error(not_found(labels, name, file));
    size_t matches = 0;
    for (bool ignore_case : {false, true}) {
      for (size_t i = 0; i < labels.size(); ++i) {
        if (glob_match(name, labels[i], ignore_case)) {
          add(i);
          ++matches;
        }
      }
      if (matches > 0) break;
    }
    if (matches == 0) throw Error(not_found(labels, name, file));
  }
  return chosen;
}

}  // namespace isoemp
