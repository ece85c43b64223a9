#include "user_files.h"

#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "support/test_paths.h"

namespace isoemp::editor {
namespace {

namespace fs = std::filesystem;

TEST(UserFiles, RecentScenesNewestFirstWithoutRepeats) {
  const UserFiles files(test::temp_path("user_files_recent"));
  fs::remove_all(files.dir());
  EXPECT_TRUE(files.recent().empty());
  for (int i = 0; i < 12; ++i) files.add_recent("/scenes/" + std::to_string(i) + ".json");
  files.add_recent("/scenes/5.json");
  const auto recent = files.recent();
  ASSERT_EQ(recent.size(), 10u);
  EXPECT_EQ(recent[0], "/scenes/5.json");
  EXPECT_EQ(recent[1], "/scenes/11.json");
  EXPECT_EQ(std::count(recent.begin(), recent.end(), "/scenes/5.json"), 1);
}

TEST(UserFiles, RecentFoldersOfTheFileDialogNewestFirstAtMostTen) {
  const UserFiles files(test::temp_path("user_files_folders"));
  fs::remove_all(files.dir());
  EXPECT_TRUE(files.recent_folders().empty());
  for (int i = 0; i < 11; ++i) files.add_recent_folder("/captures/" + std::to_string(i));
  files.add_recent_folder("/captures/3/");  // the same folder, again
  const auto folders = files.recent_folders();
  ASSERT_EQ(folders.size(), 10u);
  EXPECT_EQ(folders[0], "/captures/3");
  EXPECT_EQ(folders[1], "/captures/10");
  EXPECT_EQ(std::count(folders.begin(), folders.end(), "/captures/3"), 1);
  EXPECT_TRUE(files.recent().empty());  // apart from the recent scenes
}

TEST(UserFiles, TheRecoveryKeepsTheSceneAndWhereItBelongs) {
  const UserFiles files(test::temp_path("user_files_recovery"));
  fs::remove_all(files.dir());
  EXPECT_FALSE(files.read_recovery());
  Scene scene = load_scene(test::asset("scenes/golf_lwr4.json"));
  scene.weights.v2 = 123.0;
  files.write_recovery(scene, scene.path);
  const auto recovery = files.read_recovery();
  ASSERT_TRUE(recovery);
  EXPECT_EQ(recovery->original_path, scene.path);
  EXPECT_EQ(recovery->scene.weights.v2, 123.0);
  EXPECT_FALSE(recovery->saved_at.empty());
  // Its files still resolve to the same robot and demonstration from the recovery folder.
  EXPECT_EQ(fs::canonical(recovery->scene.resolve(recovery->scene.robot.urdf)),
            fs::canonical(test::asset("robots/lwr4.urdf")));
  files.clear_recovery();
  EXPECT_FALSE(files.read_recovery());
}

}  // namespace
}  // namespace isoemp::editor
