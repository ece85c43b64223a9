#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace isoemp::test {

// A small C3D file for tests, written the way capture systems do: header block, parameter
// blocks (group POINT: USED, SCALE, RATE, UNITS, LABELS, DESCRIPTIONS, DATA_START, FRAMES;
// more than 255 labels continue in LABELS2, ...; optional groups MANUFACTURER and TRIAL),
// then the point data with analog words interleaved. The optional fields write the variants
// vendors' files have: counts that disagree, long captures, miscounted sections.
struct C3dSpec {
  int processor = 84;  // 84 Intel, 85 DEC, 86 SGI/MIPS
  bool floats = true;  // float data (POINT:SCALE < 0) or integer data scaled by `scale`
  float scale = 0.25f;
  float rate = 100.0f;
  std::string units = "mm";
  std::vector<std::string> labels;
  std::vector<std::string> descriptions;             // empty: no POINT:DESCRIPTIONS
  std::vector<std::vector<Eigen::Vector3d>> points;  // [frame][marker], in `units`
  std::vector<std::vector<bool>> valid;              // [frame][marker]; empty: all valid
  bool invalid_as_zero = false;  // invalid samples as a zero point, residual 0 (not -1)
  int analog_words = 0;          // analog values per frame (zeros)

  // Frame counts; unset: the true count (the header's last frame clipped at 65535).
  std::optional<int> header_first, header_last;
  enum class FramesParameter { kInt, kFloat, kNone } frames_type = FramesParameter::kInt;
  std::optional<double> frames;                       // POINT:FRAMES (int: clipped at 65535)
  std::optional<double> long_frames;                  // POINT:LONG_FRAMES, float
  std::optional<std::pair<long, long>> trial_fields;  // TRIAL:ACTUAL_START/END_FIELD
  // Where the data starts; unset: the true block. DATA_START is written unless `false`.
  std::optional<int> header_data_block, data_start;
  bool write_data_start = true;
  std::optional<int> parameter_blocks;  // the section's stated block count; unset: true
  std::optional<int> used;              // POINT:USED; unset: the label count
  std::string company, software;        // MANUFACTURER, when not empty
  int padding_blocks = 0;               // empty blocks between parameters and data
};

std::string c3d_bytes(const C3dSpec& spec);
void write_c3d(const std::string& path, const C3dSpec& spec);
// What the reader should give for a coordinate: the float, or the scaled integer, stored.
double c3d_stored(const C3dSpec& spec, double value);

}  // namespace isoemp::test
