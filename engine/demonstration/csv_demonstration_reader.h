#pragma once

#include <string>

#include "demonstration/demonstration.h"

namespace isoemp {

// The project's demonstration CSV: a header row naming the columns, then one sample per row.
// Columns t, x, y, z (any order; other columns ignored), metres and seconds. Times must rise
// uniformly (within 1 % of the mean step) and are shifted to start at 0. Throws Error naming
// the file and line.
Demonstration read_csv_demonstration(const std::string& path);

}  // namespace isoemp
