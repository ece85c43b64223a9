// Writes the binary seed corpus of the C3D fuzz target into the folder given: the variants
// the reader supports (Intel, DEC and SGI processors; float and scaled-integer data; a lost
// sample; analog words), and counts that claim more frames than the file holds (Optotrak).
#include <cstdio>
#include <string>

#include "engine/demonstration/c3d_writer.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds FOLDER\n");
    return 2;
  }
  using isoemp::test::C3dSpec;
  int n = 0;
  for (int processor : {84, 85, 86}) {
    for (bool floats : {true, false}) {
      C3dSpec spec;
      spec.processor = processor;
      spec.floats = floats;
      spec.labels = {"RWristTop", "LWristTop"};
      for (int f = 0; f < 5; ++f) {
        spec.points.push_back(
            {Eigen::Vector3d(10.0 * f, 2.0, -3.0 * f), Eigen::Vector3d(1.0, 20.0 * f, 4.0)});
        spec.valid.push_back({f != 2, true});
      }
      spec.analog_words = processor == 84 && floats ? 2 : 0;
      isoemp::test::write_c3d(std::string(argv[1]) + "/seed_" + std::to_string(n++) + ".c3d", spec);
      if (processor == 84 && !floats) {  // the header and POINT:FRAMES claim 1149 frames
        spec.header_last = 1149;
        spec.frames = 1149;
        isoemp::test::write_c3d(std::string(argv[1]) + "/seed_" + std::to_string(n++) + ".c3d",
                                spec);
      }
    }
  }
  return 0;
}
