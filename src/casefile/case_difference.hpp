// The keys in which two case texts differ, for the message of a resume whose case changed.
//
// Both texts are flattened into one line per key: "[section] key" for a key of a section and
// "[[section]] N key" for one of the N-th entry of a repeated section (nested entries add their own
// "[[section]] N"), each with its value as TOML writes it; a key that only one text has is a
// difference too. The echoed texts of two configs (CaseConfig::resolved_text) state every key, so
// this lists exactly the keys the two cases give different values.
#pragma once

#include <string>
#include <vector>

namespace freeboard::casefile {

struct KeyDifference {
  std::string key;    // "[contact] restitution", "[[boundary]] 2 [[boundary.segment]] 1 superficial_velocity"
  std::string first;  // the value in the first text, or "(not set)"
  std::string second;
};

// The differing keys of two TOML texts, in the order of the first text, then keys only the second has;
// `ignored` holds keys to leave out, as "[section] key" or "[section]" / "[[section]]" for a whole one.
std::vector<KeyDifference> differing_keys(const std::string& first, const std::string& second,
                                          const std::vector<std::string>& ignored);

}  // namespace freeboard::casefile
