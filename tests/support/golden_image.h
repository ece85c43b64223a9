#pragma once

#include <string>

#include "render/png_image.h"

namespace isoemp::test {

// Compares `actual` with tests/golden/<name>.png. It passes when at least 99 % of the RGB
// channel values lie within 2/255 and, after a 3x3 box blur of both (so that an edge moved by
// a pixel is harmless), no value differs by more than 48/255. On failure it writes the actual
// image and an amplified difference next to the test binary and names both in the message.
// With ISOEMP_UPDATE_GOLDEN=1 in the environment it rewrites the golden instead.
void expect_matches_golden(const Image& actual, const std::string& name);

}  // namespace isoemp::test
