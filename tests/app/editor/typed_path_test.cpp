// The file dialog's name field: a pasted absolute path or ~/... is taken as is, a folder opens,
// what does not exist says so.
#include "typed_path.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/test_paths.h"

namespace isoemp::editor {
namespace {

namespace fs = std::filesystem;

TEST(TypedPath, AbsoluteHomeFolderAndMissingPaths) {
  const fs::path root = test::temp_path("typed_path");
  fs::remove_all(root);
  fs::create_directories(root / "captures");
  std::ofstream(root / "captures" / "swing.bvh") << "x";
  const std::string listed = (root / "elsewhere").string();  // the folder the dialog shows
  fs::create_directories(listed);

  // Pasted absolute: as is, never joined to the listed folder (with a newline from the paste).
  const std::string swing = (root / "captures" / "swing.bvh").string();
  TypedPath p = resolve_typed_path(listed, swing + "\n", false);
  EXPECT_EQ(p.kind, TypedPath::Kind::kFile);
  EXPECT_EQ(p.path, swing);

  p = resolve_typed_path(listed, (root / "captures").string() + "/", false);
  EXPECT_EQ(p.kind, TypedPath::Kind::kFolder);
  EXPECT_EQ(p.path, (root / "captures").string());

  p = resolve_typed_path((root / "captures").string(), "swing.bvh", false);
  EXPECT_EQ(p.kind, TypedPath::Kind::kFile);
  EXPECT_EQ(p.path, swing);
  p = resolve_typed_path((root / "captures").string(), "../captures", false);
  EXPECT_EQ(p.kind, TypedPath::Kind::kFolder);

  setenv("HOME", root.c_str(), 1);
  p = resolve_typed_path(listed, "~/captures/swing.bvh", false);
  EXPECT_EQ(p.kind, TypedPath::Kind::kFile);
  EXPECT_EQ(p.path, swing);
  EXPECT_EQ(expand_home("~"), root.string());
  EXPECT_EQ(expand_home("a~b"), "a~b");

  p = resolve_typed_path(listed, "/no/such/dir/swing.bvh", false);
  EXPECT_EQ(p.kind, TypedPath::Kind::kMissing);
  EXPECT_EQ(p.message, "no such file or folder: /no/such/dir/swing.bvh");
  // Saving: a new file in an existing folder is fine, one in a missing folder is not.
  p = resolve_typed_path(listed, "new.json", true);
  EXPECT_EQ(p.kind, TypedPath::Kind::kFile);
  p = resolve_typed_path(listed, "/no/such/dir/new.json", true);
  EXPECT_EQ(p.kind, TypedPath::Kind::kMissing);
  EXPECT_EQ(p.message, "no such folder: /no/such/dir");
  EXPECT_EQ(resolve_typed_path(listed, "  ", false).kind, TypedPath::Kind::kMissing);
}

}  // namespace
}  // namespace isoemp::editor
