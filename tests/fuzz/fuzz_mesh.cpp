// libFuzzer target: the mesh obstacle loader (assimp). The first byte picks the format, by
// the file extension assimp goes by; the rest is the file.
#include "common/error.h"
#include "fuzz_support.h"
#include "geometry/mesh_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kExtensions[] = {"stl", "obj", "ply", "off", "dae"};
  const std::string path = isoemp::fuzz::write_input(
      std::string("mesh.") + kExtensions[data[0] % 5], data + 1, size - 1);
  try {
    isoemp::load_mesh_file(path, Eigen::Vector3d::Ones());
  } catch (const isoemp::Error&) {
  }
  return 0;
}
