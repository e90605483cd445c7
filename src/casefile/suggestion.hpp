// "Did you mean": the closest declared name to a misspelt one.
//
// Distance is the optimal-string-alignment form of the Damerau-Levenshtein distance (insertions,
// deletions, substitutions and transpositions of adjacent characters each cost 1; Damerau 1964,
// Commun. ACM 7(3) 171). A name is suggested when it is at most 2 edits away and the edits do not
// replace the whole word, so "restitutoin" suggests "restitution" but "xy" does not suggest "lid".
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace freeboard::casefile {

// Number of single-character edits (with adjacent transpositions) that turn `a` into `b`.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `name` if it is near enough (see above); the first one on a tie.
std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace freeboard::casefile
