// isoemp edit --headless: the whole editor drawn into a PNG with no display, compared with
// golden screenshots; and its bad-input cases.
#include <filesystem>

#include <gtest/gtest.h>

#include "render/png_image.h"
#include "support/cli_runner.h"
#include "support/golden_image.h"
#include "support/test_paths.h"

namespace {

using isoemp::test::asset;
using isoemp::test::run_isoemp;
using isoemp::test::temp_path;

TEST(EditCommand, HeadlessScreenshotAfterUpdatesMatchesTheGolden) {
  const std::string png = temp_path("edit_letter.png");
  std::string err;
  ASSERT_EQ(run_isoemp("edit " + asset("scenes/letter_a_planar3r.json") + " --headless --png " +
                           png + " --size 960x600 --updates 5",
                       &err),
            0)
      << err;
  const isoemp::Image image = isoemp::read_png(png);
  EXPECT_EQ(image.width, 960);
  EXPECT_EQ(image.height, 600);
  isoemp::test::expect_matches_golden(image, "editor_letter_a_5_updates");
}

TEST(EditCommand, HeadlessScreenshotOfTheArmSceneMatchesTheGolden) {
  const std::string png = temp_path("edit_golf_arm.png");
  std::string err;
  ASSERT_EQ(run_isoemp("edit " + asset("scenes/golf_lwr4_arm.json") + " --headless --png " + png +
                           " --size 1280x800",
                       &err),
            0)
      << err;
  isoemp::test::expect_matches_golden(isoemp::read_png(png), "editor_golf_lwr4_arm");
}

TEST(EditCommand, BadInputIsOneLineAndStatusTwo) {
  std::string err;
  EXPECT_EQ(run_isoemp("edit " + asset("scenes/golf_lwr4.json") + " --headless", &err), 2);
  EXPECT_NE(err.find("--headless: needs --png"), std::string::npos) << err;
  EXPECT_EQ(run_isoemp("edit /no/such/scene.json --headless --png " + temp_path("x.png"), &err), 2);
  EXPECT_NE(err.find("/no/such/scene.json"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(std::filesystem::exists(temp_path("x.png")));
  EXPECT_EQ(run_isoemp("edit " + asset("scenes/golf_lwr4.json") + " --headless --png " +
                           temp_path("y.png") + " --size 12by4",
                       &err),
            2);
  EXPECT_NE(err.find("--size"), std::string::npos) << err;
}

}  // namespace
