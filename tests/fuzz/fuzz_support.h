#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

// Shared by the fuzz targets: the readers take paths, so each input is written to a file in a
// folder of this process first (libFuzzer runs one input at a time per process).
namespace isoemp::fuzz {

inline const std::string& work_dir() {
  static const std::string dir = [] {
    const char* base = std::getenv("TMPDIR");
    const std::string d =
        std::string(base && *base ? base : "/tmp") + "/isoemp_fuzz_" + std::to_string(getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::string write_input(const std::string& name, const std::uint8_t* data,
                               std::size_t size) {
  const std::string path = work_dir() + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// The folder a scene's relative paths resolve against: robot.urdf and demo.csv (copies of
// shipped assets) and box.obj, a tetrahedron.
inline void prepare_scene_folder(const std::string& assets) {
  namespace fs = std::filesystem;
  const std::string dir = work_dir();
  fs::copy_file(assets + "/robots/planar3r.urdf", dir + "/robot.urdf",
                fs::copy_options::overwrite_existing);
  fs::copy_file(assets + "/demos/letter_a.csv", dir + "/demo.csv",
                fs::copy_options::overwrite_existing);
  const char box[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
  write_input("box.obj", reinterpret_cast<const std::uint8_t*>(box), sizeof(box) - 1);
}

}  // namespace isoemp::fuzz
