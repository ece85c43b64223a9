#pragma once

#include <string>
#include <vector>

namespace isoemp {

// Helpers shared by the text readers (CSV, TRC).

// Splits at `separator`, trimming blanks and '\r' from each cell; a trailing separator
// gives a last empty cell.
std::vector<std::string> split_cells(const std::string& line, char separator);
// Splits at runs of blanks (TRC files written with spaces).
std::vector<std::string> split_blanks(const std::string& line);
// A whole-cell finite number.
bool parse_number(const std::string& text, double* value);
// Empty, "nan" or "NaN": the capture lost the point there.
bool is_missing(const std::string& text);
// A line of blanks only (or empty).
bool is_blank(const std::string& line);

}  // namespace isoemp
