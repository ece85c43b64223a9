#include "support/golden_image.h"

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

namespace isoemp::test {
namespace {

std::vector<float> blurred(const Image& image) {
  std::vector<float> out(static_cast<size_t>(image.width) * image.height * 3, 0.f);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        float sum = 0.f;
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= image.width || yy >= image.height) continue;
            sum += image.rgba[(static_cast<size_t>(yy) * image.width + xx) * 4 + c];
            ++n;
          }
        }
        out[(static_cast<size_t>(y) * image.width + x) * 3 + c] = sum / n;
      }
    }
  }
  return out;
}

}  // namespace

void expect_matches_golden(const Image& actual, const std::string& name) {
  const std::string golden_path = std::string(ISOEMP_GOLDEN_DIR) + "/" + name + ".png";
  const char* update = std::getenv("ISOEMP_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    write_png(golden_path, actual);
    std::printf("rewrote %s\n", golden_path.c_str());
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(golden_path))
      << golden_path << " is missing: run the test with ISOEMP_UPDATE_GOLDEN=1 to create it";
  const Image golden = read_png(golden_path);
  ASSERT_EQ(golden.width, actual.width) << name;
  ASSERT_EQ(golden.height, actual.height) << name;

  size_t close = 0, total = 0;
  Image diff{actual.width, actual.height, std::vector<std::uint8_t>(actual.rgba.size(), 255)};
  for (size_t i = 0; i < actual.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const int d = std::abs(int(actual.rgba[i]) - int(golden.rgba[i]));
    close += d <= 2 ? 1 : 0;
    ++total;
    diff.rgba[i] = static_cast<std::uint8_t>(255 - std::min(255, 8 * d));
  }
  const std::vector<float> a = blurred(actual), g = blurred(golden);
  float largest = 0.f;
  for (size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(a[i] - g[i]));
  const double fraction = static_cast<double>(close) / total;
  if (fraction < 0.99 || largest > 48.f) {
    const std::string dir = ::testing::TempDir() + "golden_failures";
    std::filesystem::create_directories(dir);
    const std::string actual_path = dir + "/" + name + ".actual.png";
    const std::string diff_path = dir + "/" + name + ".diff.png";
    write_png(actual_path, actual);
    write_png(diff_path, diff);
    ADD_FAILURE() << name << ": " << 100.0 * fraction
                  << " % of channel values within 2/255 (need 99 %), "
                  << "largest blurred difference " << largest << "/255 (cap 48); actual image "
                  << actual_path << ", difference " << diff_path;
  }
}

}  // namespace isoemp::test
