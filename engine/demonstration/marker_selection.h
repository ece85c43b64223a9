#pragma once

#include <string>
#include <vector>

namespace isoemp {

// Indices of the `wanted` labels among `labels` (exact match, else case-insensitive). With
// nothing wanted, a file holding one marker gives that one. Throws Error naming the file and
// the labels it has when a label is missing or the choice is ambiguous.
std::vector<int> select_markers(const std::vector<std::string>& labels,
                                const std::vector<std::string>& wanted, const std::string& file);

// "A, B, C" (the first `limit`, then "... (N in all)") for messages.
std::string label_list(const std::vector<std::string>& labels, size_t limit = 40);

}  // namespace isoemp
