#pragma once

#include <stdexcept>
#include <string>

namespace isoemp {

// A user's input is wrong (a file, a field, a value). The message names where and what was
// expected; front-ends print it as one line and exit with status 2.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace isoemp
