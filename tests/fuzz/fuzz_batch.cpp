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
  const std::string dir = isoemp::fuzz::work_dir();
  const std::string assets = ISOEMP_ASSETS_DIR;
  const auto copy = [&](const std::string& from, const std::string& to) {
    fs::copy_file(from, dir + "/" + to, fs::copy_options::overwrite_existing);
  };
  copy(assets + "/robots/planar3r.urdf", "robot.urdf");
  copy(assets + "/demos/letter_a.csv", "demo.csv");
  copy(ISOEMP_FUZZ_SEEDS "/scene/full.json", "scene.json");
  copy(ISOEMP_FUZZ_SEEDS "/scene/full.json", "scene_b.json");
  const char box[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
  isoemp::fuzz::write_input("box.obj", reinterpret_cast<const std::uint8_t*>(box), sizeof(box) - 1);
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
