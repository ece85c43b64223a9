#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace isoemp::test {

// A small C3D file for tests, written the way capture systems do: header block, parameter
// blocks (group POINT: USED, SCALE, RATE, UNITS, LABELS, FRAMES), then the point data.
struct C3dSpec {
  int processor = 84;  // 84 Intel, 85 DEC, 86 SGI/MIPS
  bool floats = true;  // float data (POINT:SCALE < 0) or integer data scaled by `scale`
  float scale = 0.25f;
  float rate = 100.0f;
  std::string units = "mm";
  std::vector<std::string> labels;
  std::vector<std::vector<Eigen::Vector3d>> points;  // [frame][marker], in `units`
  std::vector<std::vector<bool>> valid;              // [frame][marker]; empty: all valid
  int analog_words = 0;                              // analog values per frame (zeros)
};

std::string c3d_bytes(const C3dSpec& spec);
void write_c3d(const std::string& path, const C3dSpec& spec);
// What the reader should give for a coordinate: the float, or the scaled integer, stored.
double c3d_stored(const C3dSpec& spec, double value);

}  // namespace isoemp::test
