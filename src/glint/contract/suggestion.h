// "did you mean" hints for misspelt names: the closest candidate within a small edit distance.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace glint {

// Levenshtein distance: insertions, deletions and substitutions, one each.
size_t edit_distance(std::string_view a, std::string_view b);

// " (did you mean \"NAME\"?)" for the closest candidate at most two edits from `key`, else "".
std::string did_you_mean(std::string_view key, const std::vector<std::string>& candidates);

}  // namespace glint
