#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace isoemp::cli {

// Parses "1,2.5,-3" into numbers; throws Error naming `option` on a non-number, or when
// `expected` > 0 and the count differs.
std::vector<double> parse_number_list(const std::string& text, const std::string& option,
                                      int expected = 0);

// For a number option: CLI11 reads "inf" and "nan" as numbers; this refuses them.
CLI::Validator finite_number();

}  // namespace isoemp::cli
