#pragma once

#include <string>

namespace isoemp::test {

// Path of a shipped asset, e.g. asset("robots/lwr4.urdf").
std::string asset(const std::string& relative);
// A path in the test temp folder unique to this process (ctest runs cases in parallel).
std::string temp_path(const std::string& name);
// Writes text to temp_path(name) and returns that path.
std::string write_temp_file(const std::string& name, const std::string& text);

}  // namespace isoemp::test
