#pragma once

#include <optional>
#include <string>

namespace isoemp {

// The whole file at `path` as its bytes. Throws Error "<path>: cannot open <what>" when it
// cannot be opened (what: e.g. "scene file"; empty: nothing after "cannot open").
std::string read_file_text(const std::string& path, const std::string& what = "");
// The same, or nothing when the file cannot be opened (a file that may not be there yet).
std::optional<std::string> read_file_text_if_present(const std::string& path);

}  // namespace isoemp
