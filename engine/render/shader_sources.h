#pragma once

#include <string>

namespace isoemp::render {

// GLSL source of shaders/<name>, embedded at build time; nullptr for an unknown name.
const std::string* shader_source(const std::string& name);

}  // namespace isoemp::render
