// libFuzzer target: a scene from JSON text, its relative paths resolved against a temp folder
// holding robot.urdf, demo.csv and box.obj (copies of shipped assets), then the Problem it
// builds and its JSON again.
#include "common/error.h"
#include "fuzz_support.h"
#include "scene/problem_builder.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool ready = (isoemp::fuzz::prepare_scene_folder(ISOEMP_ASSETS_DIR), true);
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
