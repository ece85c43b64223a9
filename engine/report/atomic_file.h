#pragma once

#include <string>

namespace isoemp {

// Writes `content` to a temporary file beside `path`, then renames it into place: a reader
// sees the old file or the new one, never half of one. Creates missing parent directories.
// Throws Error naming the path when the disk refuses.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace isoemp
