#include "glint/contract/suggestion.h"

#include <algorithm>

namespace glint {

size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string did_you_mean(std::string_view key, const std::vector<std::string>& candidates) {
  std::string hint;
  size_t best = 3;
  for (const auto& c : candidates)
    if (const size_t d = edit_distance(key, c); d < best) {
      best = d;
      hint = " (did you mean \"" + c + "\"?)";
    }
  return hint;
}

}  // namespace glint
