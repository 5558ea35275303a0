#pragma once
// "Did you mean ...?" for a misspelt name: the known names within a small edit distance of it.
#include <string>
#include <string_view>
#include <vector>

namespace skyweave {

/// Edit distance: insertions, deletions, substitutions and swaps of neighbouring letters (optimal string
/// alignment), case-insensitive.
size_t edit_distance(std::string_view a, std::string_view b);
/// " (did you mean A or B?)" naming the candidates closest to `word` (at most 3, within a third of its length,
/// at least 1, at most 3 edits), or "" when none is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string_view>& candidates);

}  // namespace skyweave
