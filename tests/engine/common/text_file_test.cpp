// Reading a whole file: its bytes as they are, a clear error naming it, or nothing when absent.
#include "common/text_file.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

TEST(TextFile, ReadsEveryByteAndNamesAFileItCannotOpen) {
  const std::string text = std::string("a,b\r\n1,2\n") + '\0' + "tail";
  const std::string path = test::write_temp_file("text_file.csv", text);
  EXPECT_EQ(read_file_text(path), text);
  EXPECT_EQ(read_file_text_if_present(path).value_or(""), text);
  const std::string missing = test::temp_path("no_such_file.csv");
  EXPECT_FALSE(read_file_text_if_present(missing).has_value());
  try {
    read_file_text(missing, "scene file");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open scene file");
  }
}

}  // namespace
}  // namespace isoemp
