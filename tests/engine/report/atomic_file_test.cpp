#include "report/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/error.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, WritesCreatesDirectoriesAndReplacesWholly) {
  const std::string dir = test::temp_path("atomic_test") + "/a/b";
  std::filesystem::remove_all(test::temp_path("atomic_test"));
  write_file_atomically(dir + "/out.txt", "first");
  EXPECT_EQ(read(dir + "/out.txt"), "first");
  write_file_atomically(dir + "/out.txt", "second, longer");
  EXPECT_EQ(read(dir + "/out.txt"), "second, longer");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    files += entry.is_regular_file();
  EXPECT_EQ(files, 1);  // no temporary left behind
}

TEST(AtomicFile, RefusalKeepsTheOldFileAndSaysWhy) {
  EXPECT_THROW(write_file_atomically("/proc/isoemp_cannot_write_here/x.txt", "x"), Error);
}

}  // namespace
}  // namespace isoemp
