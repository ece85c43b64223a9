#include "demonstration/csv_demonstration_reader.h"

#include <fstream>

#include <gtest/gtest.h>

#include "common/error.h"
#include "support/test_paths.h"

namespace isoemp {
namespace {

TEST(CsvDemonstration, ReadsColumnsByNameAndShiftsTime) {
  const std::string path = test::write_temp_file(
      "demo_ok.csv", "# comment\nz,t,x,extra,y\n3,1.0,1,9,2\n6,1.5,4,9,5\n9,2.0,7,9,8\n");
  const Demonstration d = read_csv_demonstration(path);
  ASSERT_EQ(d.samples(), 3);
  EXPECT_DOUBLE_EQ(d.t[0], 0.0);
  EXPECT_DOUBLE_EQ(d.dt(), 0.5);
  EXPECT_DOUBLE_EQ(d.position(2, 0), 7);
  EXPECT_DOUBLE_EQ(d.position(2, 1), 8);
  EXPECT_DOUBLE_EQ(d.position(2, 2), 9);
}

void expect_error(const std::string& text, const std::string& fragment) {
  const std::string path = test::write_temp_file("demo_bad.csv", text);
  try {
    read_csv_demonstration(path);
    ADD_FAILURE() << "no error for: " << text;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(CsvDemonstration, BadFilesNameTheLine) {
  expect_error("", "empty file");
  expect_error("t,y,z\n0,1,2\n", "header has no column 'x'");  // (x,y alone is planar)
  expect_error("t,x,y,z\n0,1,2,3\n0.1,1,2\n", "demo_bad.csv:3: expected 4 values, got 3");
  expect_error("t,x,y,z\n0,1,2,3\n0.1,1,abc,3\n",
               "demo_bad.csv:3: column 'y': 'abc' is not a number");
  expect_error("t,x,y,z\n0,1,2,3\n", "at least 2 samples");
  expect_error("t,x,y,z\n0,1,2,3\n0.1,1,2,3\n0.3,1,2,3\n", "uniform steps");
  EXPECT_THROW(read_csv_demonstration("/no/such/demo.csv"), Error);
}

TEST(CsvDemonstration, XAndYWithoutZArePlanar) {
  // Tablet or pen data: no z column, read at z = 0.
  const std::string path =
      test::write_temp_file("demo_planar.csv", "t,x,y\n0,0.1,0.2\n0.5,0.3,0.4\n1.0,0.5,0.6\n");
  const Demonstration d = read_csv_demonstration(path);
  ASSERT_EQ(d.samples(), 3);
  EXPECT_DOUBLE_EQ(d.position(2, 0), 0.5);
  EXPECT_DOUBLE_EQ(d.position(2, 1), 0.6);
  EXPECT_DOUBLE_EQ(d.position.col(2).cwiseAbs().maxCoeff(), 0.0);
  // Without y it is still refused, naming the column.
  expect_error("t,x,z\n0,1,2\n1,2,3\n", "header has no column 'y'");
}

}  // namespace
}  // namespace isoemp
