#pragma once

#include <string>
#include <vector>

namespace isoemp::cli {

// Parses "1,2.5,-3" into numbers; throws Error naming `option` on a non-number, or when
// `expected` > 0 and the count differs.
std::vector<double> parse_number_list(const std::string& text, const std::string& option,
                                      int expected = 0);

}  // namespace isoemp::cli
