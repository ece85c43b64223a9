#pragma once

#include <string>

namespace isoemp {

// A fingerprint of a file's contents ("fnv1a64:" and 16 hex digits; FNV-1a over the bytes),
// so that a batch can tell whether an input changed since a job ran. Not for security.
// Throws Error naming the file when it cannot be read.
std::string file_content_hash(const std::string& path);

}  // namespace isoemp
