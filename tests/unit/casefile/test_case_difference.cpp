// The keys in which two case texts differ (casefile/case_difference.hpp): values of sections, of
// entries of repeated sections and of nested entries, keys only one text has, and ignored keys.
#include <catch2/catch.hpp>

#include "casefile/case_difference.hpp"

using freeboard::casefile::differing_keys;

TEST_CASE("differing keys name the section or entry, with both values", "[unit][casefile]") {
  const std::string first = R"([contact]
restitution = 0.94
friction = 0.3
[run]
end_time = 1.0
[[boundary]]
side = "y-low"
  [[boundary.segment]]
  superficial_velocity = 0.794
  [[boundary.segment]]
  superficial_velocity = 5.64
)";
  std::string second = first;
  second.replace(second.find("0.94"), 4, "0.9");
  second.replace(second.find("5.64"), 4, "8.64");
  second.replace(second.find("end_time = 1.0"), 14, "end_time = 2.0");
  second += "[[tracer]]\nname = \"gas\"\n";
  const auto differences = differing_keys(first, second, {"[run] end_time"});
  REQUIRE(differences.size() == 3);
  CHECK(differences[0].key == "[contact] restitution");
  CHECK(differences[0].first == "0.94");
  CHECK(differences[0].second == "0.9");
  CHECK(differences[1].key == "[[boundary]] 1 [[boundary.segment]] 2 superficial_velocity");
  CHECK(differences[1].second == "8.64");
  CHECK(differences[2].key == "[[tracer]] 1 name");
  CHECK(differences[2].first == "(not set)");
  CHECK(differences[2].second == "\"gas\"");
  // A whole section can be ignored, and equal texts differ in nothing.
  CHECK(differing_keys(first, second, {"[run]", "[contact]", "[[boundary]]", "[[tracer]]"}).empty());
  CHECK(differing_keys(first, first, {}).empty());
}
