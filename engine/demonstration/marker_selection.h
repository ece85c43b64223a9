#pragma once

#include <string>
#include <vector>

namespace isoemp {

// Indices of the `wanted` labels among `labels`, each once, in the order asked. A name is
// matched exactly, else case-insensitively; a name with '*' (any run of characters) or '?'
// (one character) that matches no label exactly is a pattern and gives every label it
// matches (case-sensitive matches, else case-insensitive ones), e.g. "Subject01:*WRIST*".
// With nothing wanted, a file holding one marker gives that one. Throws Error naming the
// file, the nearest labels and the labels it has when a name matches nothing, or when
// nothing is wanted of a file holding several.
std::vector<int> select_markers(const std::vector<std::string>& labels,
                                const std::vector<std::string>& wanted, const std::string& file);

// Whether `text` matches the pattern (`*` any run, `?` one character).
bool glob_match(const std::string& pattern, const std::string& text, bool ignore_case = false);

// The labels nearest to `name` (a label or a pattern), at most `limit`: those fewest edits
// away, if within a quarter of its length (at least 2); case ignored, wildcards free.
std::vector<std::string> nearest_labels(const std::vector<std::string>& labels,
                                        const std::string& name, size_t limit = 5);

// "A, B, C" (the first `limit`, then "... (N in all)") for messages.
std::string label_list(const std::vector<std::string>& labels, size_t limit = 40);

}  // namespace isoemp
