// libFuzzer target: a batch manifest from JSON text, in a temp folder holding scene.json (the
// scene target's full seed, on robot.urdf, demo.csv and box.obj as there); the
// manifest's globs, overrides and every job's scene are expanded and checked, nothing runs.
#include <filesystem>

#include "batch/batch_manifest.h"
#include "common/error.h"
#include "fuzz_support.h"

namespace {

void prepare_folder() {
  namespace fs = std::filesystem;
  isoemp::fuzz::prepare_scene_folder(ISOEMP_ASSETS_DIR);
  const std::string dir = isoemp::fuzz::work_dir();
  for (const char* name : {"scene.json", "scene_b.json"}) {
    fs::copy_file(ISOEMP_FUZZ_SEEDS "/scene/full.json", dir + "/" + name,
                  fs::copy_options::overwrite_existing);
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool ready = (prepare_folder(), true);
  (void)ready;
  const std::string path = isoemp::fuzz::write_input("manifest.json", data, size);
  try {
    isoemp::BatchOverrides overrides;
    overrides.out = isoemp::fuzz::work_dir() + "/out";  // never where the manifest says
    isoemp::load_batch_manifest(path, overrides);
  } catch (const isoemp::Error&) {
  }
  return 0;
}
