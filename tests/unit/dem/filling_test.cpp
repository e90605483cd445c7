// Filling places non-overlapping particles inside the box, reproducibly, and refuses impossible fills.
#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "dem/filling.hpp"

using namespace freeboard;

TEST_CASE("lattice and random fills place non-overlapping spheres inside the region", "[unit][dem][filling]") {
  const double d = 1.2e-3;
  const dem::FillRegion region{{{0.0, 0.0, 0.0}}, {{0.02, 0.02, 0.0096}}};
  for (auto pattern : {dem::FillPattern::lattice, dem::FillPattern::random}) {
    const auto centres = dem::fill_positions(region, 400, d, 0.1, pattern, 4);
    REQUIRE(centres.size() == 400);
    for (std::size_t i = 0; i < centres.size(); ++i) {
      for (int a = 0; a < 3; ++a) {
        CHECK(centres[i][a] >= region.lower[a] + 0.5 * d - 1e-15);
        CHECK(centres[i][a] <= region.upper[a] - 0.5 * d + 1e-15);
      }
      for (std::size_t j = i + 1; j < centres.size(); ++j) CHECK(norm(centres[j] - centres[i]) >= d * (1 - 1e-12));
    }
    CHECK(centres == dem::fill_positions(region, 400, d, 0.1, pattern, 4));
  }
  CHECK_THROWS_AS(dem::fill_positions(region, 100000, d, 0.1, dem::FillPattern::lattice, 4), CaseError);
}
