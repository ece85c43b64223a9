#include "support/test_paths.h"

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

namespace isoemp::test {

std::string asset(const std::string& relative) {
  return std::string(ISOEMP_ASSETS_DIR) + "/" + relative;
}

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + std::to_string(getpid()) + "_" + name;
}

std::string write_temp_file(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

}  // namespace isoemp::test
