#include "render/png_image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include "common/error.h"
#include "report/atomic_file.h"

namespace isoemp {

void write_png(const std::string& path, const Image& image) {
  std::string bytes;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
  };
  if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, 4, image.rgba.data(),
                              image.width * 4)) {
    throw Error(path + ": cannot encode PNG");
  }
  write_file_atomically(path, bytes);
}

Image read_png(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) throw Error(path + ": cannot read PNG (" + stbi_failure_reason() + ")");
  Image image{w, h, std::vector<std::uint8_t>(data, data + static_cast<size_t>(w) * h * 4)};
  stbi_image_free(data);
  return image;
}

}  // namespace isoemp
