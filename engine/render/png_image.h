#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace isoemp {

// 8-bit RGBA pixels, rows top to bottom.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

// Encodes to PNG in memory, then writes atomically. Throws Error naming the path.
void write_png(const std::string& path, const Image& image);
// Reads any PNG as RGBA. Throws Error naming the path.
Image read_png(const std::string& path);

}  // namespace isoemp
