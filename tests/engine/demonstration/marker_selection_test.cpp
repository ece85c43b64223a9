#include "demonstration/marker_selection.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace isoemp {
namespace {

const std::vector<std::string> kVicon = {"Subject01:LWRA",   "Subject01:LWRB",   "Subject01:RWRIST",
                                         "Subject01:LWRIST", "Subject02:RWRIST", "*12",
                                         "Subject01:RELB"};

std::string error_of(const std::vector<std::string>& wanted) {
  try {
    select_markers(kVicon, wanted, "f.c3d");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(GlobMatch, StarsAndQuestionMarks) {
  EXPECT_TRUE(glob_match("Subject01:*WRIST*", "Subject01:RWRIST"));
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_TRUE(glob_match("a*b*c", "axxbyyc"));
  EXPECT_TRUE(glob_match("a?c", "abc"));
  EXPECT_FALSE(glob_match("a?c", "ac"));
  EXPECT_FALSE(glob_match("a*b", "abc"));
  EXPECT_FALSE(glob_match("*wrist*", "Subject01:RWRIST"));
  EXPECT_TRUE(glob_match("*wrist*", "Subject01:RWRIST", true));
  // Many stars against a long near-miss stay fast (no exponential back-tracking).
  EXPECT_FALSE(glob_match("*a*a*a*a*a*a*a*a*b", std::string(2000, 'a')));
}

TEST(SelectMarkers, PatternsGiveEveryMatchOnceInLabelOrder) {
  EXPECT_EQ(select_markers(kVicon, {"Subject01:*WRIST*"}, "f"), (std::vector<int>{2, 3}));
  EXPECT_EQ(select_markers(kVicon, {"*:RWRIST"}, "f"), (std::vector<int>{2, 4}));
  EXPECT_EQ(select_markers(kVicon, {"Subject01:LWR?"}, "f"), (std::vector<int>{0, 1}));
  // Case-insensitive matches only when no case-sensitive one.
  EXPECT_EQ(select_markers(kVicon, {"subject01:*wrist"}, "f"), (std::vector<int>{2, 3}));
  // A marker named twice counts once in the mean.
  EXPECT_EQ(select_markers(kVicon, {"Subject01:RWRIST", "Subject01:*WRIST"}, "f"),
            (std::vector<int>{2, 3}));
  // An exact label wins over the pattern reading of its '*'.
  EXPECT_EQ(select_markers(kVicon, {"*12"}, "f"), (std::vector<int>{5}));
  EXPECT_EQ(select_markers(kVicon, {"subject01:relb"}, "f"), (std::vector<int>{6}));
}

TEST(SelectMarkers, NoMatchListsTheNearestNames) {
  const std::string e = error_of({"Subject01:*WRSIT*"});
  EXPECT_NE(e.find("f.c3d: no marker matches 'Subject01:*WRSIT*' (nearest: Subject01:RWRIST, "
                   "Subject01:LWRIST; the file has: Subject01:LWRA"),
            std::string::npos)
      << e;
  const std::string plain = error_of({"Subject01:RWRST"});
  EXPECT_NE(plain.find("no marker 'Subject01:RWRST' (nearest: Subject01:RWRIST; the file has:"),
            std::string::npos)
      << plain;
  // Nothing near: the labels alone.
  EXPECT_NE(error_of({"Pelvis"}).find("no marker 'Pelvis' (the file has: Subject01:LWRA,"),
            std::string::npos);
  EXPECT_NE(error_of({}).find("choose a marker (7 in the file"), std::string::npos);
}

}  // namespace
}  // namespace isoemp
