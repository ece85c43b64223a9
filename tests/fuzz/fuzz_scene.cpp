// libFuzzer target: a scene from JSON text, its relative paths resolved against a temp folder
// holding robot.urdf, demo.csv and box.obj (copies of shipped assets), then the Problem it
// builds and its JSON again.
#include <filesystem>

#include "common/error.h"
#include "fuzz_support.h"
#include "scene/problem_builder.h"
#include "scene/scene.h"

namespace {

void prepare_folder() {
  namespace fs = std::filesystem;
  const std::string dir = isoemp::fuzz::work_dir();
  const std::string assets = ISOEMP_ASSETS_DIR;
  fs::copy_file(assets + "/robots/planar3r.urdf", dir + "/robot.urdf",
                fs::copy_options::overwrite_existing);
  fs::copy_file(assets + "/demos/letter_a.csv", dir + "/demo.csv",
                fs::copy_options::overwrite_existing);
  const char box[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
  isoemp::fuzz::write_input("box.obj", reinterpret_cast<const std::uint8_t*>(box), sizeof(box) - 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool ready = (prepare_folder(), true);
  (void)ready;
  const std::string path = isoemp::fuzz::write_input("scene.json", data, size);
  try {
    const isoemp::Scene scene = isoemp::load_scene(path);
    isoemp::scene_to_json(scene);
    isoemp::build_problem(scene);
  } catch (const isoemp::Error&) {
  }
  return 0;
}
