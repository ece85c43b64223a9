#include "support/test_paths.h"

#include <unistd.h>

#include <gtest/gtest.h>

namespace isoemp::test {

std::string asset(const std::string& relative) {
  return std::string(ISOEMP_ASSETS_DIR) + "/" + relative;
}

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + std::to_string(getpid()) + "_" + name;
}

}  // namespace isoemp::test
