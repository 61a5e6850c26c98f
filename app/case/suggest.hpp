// "Did you mean ...?" for misspelt keys and names.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace blunt {

// The candidate closest to `word` by edit distance (case-insensitive), or "" when none is close
// enough to be a plausible typo (distance at most 2, and at most half the longer word).
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

} // namespace blunt
