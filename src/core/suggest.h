// "Did you mean ...?" for misspelt names: keys and block types of scene files, functions of
// Implicit expressions.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace raycast {

// Optimal string alignment distance (Damerau-Levenshtein where no substring is edited twice):
// insertions, deletions, substitutions and swaps of two neighbouring characters cost 1 each.
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate nearest to `name`, or "" when none is close enough to be a likely misspelling:
// a match ignoring case wins; otherwise the distance must be at most max(2, |name| / 3) and
// smaller than both names' lengths (so `X` does not suggest `Id`). Ties go to the earlier candidate.
std::string nearestName(std::string_view name, std::span<const std::string_view> candidates);

// "; did you mean 'Radius'?" for the nearest candidate, or "" when there is none.
std::string didYouMean(std::string_view name, std::span<const std::string_view> candidates);

}  // namespace raycast
