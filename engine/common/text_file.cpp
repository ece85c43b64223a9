#include "common/text_file.h"

#include <fstream>
#include <sstream>

#include "common/error.h"

namespace isoemp {

std::optional<std::string> read_file_text_if_present(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string read_file_text(const std::string& path, const std::string& what) {
  std::optional<std::string> text = read_file_text_if_present(path);
  if (!text) throw Error(path + ": cannot open" + (what.empty() ? "" : " " + what));
  return *std::move(text);
}

}  // namespace isoemp
