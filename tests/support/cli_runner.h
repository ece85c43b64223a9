#pragma once

#include <string>

namespace isoemp::test {

// Runs the built isoemp binary with `args` and no display (rendering must go through OSMesa
// alone); returns its exit status and, when asked, what it wrote to stderr and stdout.
int run_isoemp(const std::string& args, std::string* err = nullptr, std::string* out = nullptr);
// A whole text file ("" when it cannot be read).
std::string read_text_file(const std::string& path);

}  // namespace isoemp::test
