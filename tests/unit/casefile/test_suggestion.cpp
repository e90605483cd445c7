// Edit distance and "did you mean" suggestions.
#include <catch2/catch.hpp>

#include "casefile/suggestion.hpp"

using freeboard::casefile::closest_name;
using freeboard::casefile::edit_distance;

TEST_CASE("edit distance counts insertions, deletions, substitutions and transpositions", "[unit][casefile]") {
  CHECK(edit_distance("restitution", "restitution") == 0);
  CHECK(edit_distance("restitutoin", "restitution") == 1);  // one adjacent transposition
  CHECK(edit_distance("frction", "friction") == 1);
  CHECK(edit_distance("frixtion", "friction") == 1);
  CHECK(edit_distance("skn", "skin") == 1);
  CHECK(edit_distance("", "lid") == 3);
  CHECK(edit_distance("kitten", "sitting") == 3);
}

TEST_CASE("a suggestion is the nearest name within two edits", "[unit][casefile]") {
  const std::vector<std::string> keys = {"restitution", "friction", "wall_friction", "limit_force"};
  CHECK(closest_name("restitutoin", keys) == "restitution");
  CHECK(closest_name("wall_fricton", keys) == "wall_friction");
  CHECK(closest_name("viscosity", keys) == std::nullopt);
  // Two edits on a two-letter name would replace all of it.
  CHECK(closest_name("xy", std::vector<std::string>{"lid"}) == std::nullopt);
}
