// Bubbles: a disc-shaped void in a dense bed is found with its area, equivalent diameter and centroid;
// the freeboard and a bubble open to it are not bubbles; the bed surface is interpolated where eps
// crosses the threshold; a rising bubble is one track with its rise velocity, two side by side two.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "diagnostics/bubble_tracker.hpp"
#include "diagnostics/bubbles.hpp"

using namespace freeboard;

namespace {

// The paper's cells: 61 x 148 of 3.28 x 3.6 mm.
const StaggeredGrid grid = StaggeredGrid::box({61, 148, 1}, {{0.2001, 0.5328, 0.0096}});

// A bed of eps = 0.4 up to `surface`, the freeboard above, and discs of eps = 1 (centre x, y, radius).
CellField bed_with_discs(double surface, const std::vector<std::array<double, 3>>& discs) {
  CellField void_fraction(grid, 1.0);
  for_each_interior(void_fraction.layout, [&](const Index3& cell) {
    const Vec3 centre = grid.cell_centre(cell);
    double eps = centre[1] < surface ? 0.4 : 1.0;
    for (const auto& disc : discs)
      if (std::hypot(centre[0] - disc[0], centre[1] - disc[1]) < disc[2]) eps = 1.0;
    void_fraction(cell) = eps;
  });
  return void_fraction;
}

}  // namespace

TEST_CASE("diagnostics: a disc-shaped void in the bed is one bubble with its size and centroid",
          "[unit][diagnostics]") {
  // A 40 mm bubble at (0.1, 0.08) and one that breaks through the surface at 0.2 m (erupting).
  const CellField field = bed_with_discs(0.2, {{0.1, 0.08, 0.02}, {0.05, 0.195, 0.015}});
  const std::vector<diagnostics::Bubble> bubbles = diagnostics::find_bubbles(grid, field);
  REQUIRE(bubbles.size() == 1);
  const diagnostics::Bubble& bubble = bubbles[0];
  // The discrete area is the cells whose centres lie in the disc: within 10 % of pi r^2 for a disc
  // about six cells across (the staircase), and the diameter within one cell.
  CHECK(bubble.area == Approx(std::numbers::pi * 0.02 * 0.02).epsilon(0.10));
  CHECK(std::abs(bubble.equivalent_diameter - 0.04) < grid.spacing[0]);
  CHECK(bubble.n_cells == int(std::lround(bubble.area / (grid.spacing[0] * grid.spacing[1]))));
  // The centroid of a symmetric staircase lies within half a cell of the disc centre.
  CHECK(std::abs(bubble.centroid[0] - 0.1) < 0.5 * grid.spacing[0]);
  CHECK(std::abs(bubble.centroid[1] - 0.08) < 0.5 * grid.spacing[1]);
  CHECK(bubble.lowest > 0.06 - grid.spacing[1]);
  CHECK(bubble.highest < 0.10 + grid.spacing[1]);
}

TEST_CASE("diagnostics: the bed surface is interpolated where eps crosses the threshold", "[unit][diagnostics]") {
  CellField field(grid, 1.0);
  // eps rises linearly over rows 60..64 from 0.4 to 1.0 in column i, so 0.8 is crossed at a known height.
  for_each_interior(field.layout, [&](const Index3& cell) {
    const int j = cell[1];
    field(cell) = j < 60 ? 0.4 : j > 64 ? 1.0 : 0.4 + 0.15 * (j - 60);
  });
  const std::vector<double> heights = diagnostics::bed_surface_heights(grid, field);
  REQUIRE(heights.size() == 61);
  // Rows 62 (0.7) and 63 (0.85): 0.8 lies 2/3 of the way from centre 62 to centre 63.
  const double expected = (62.5 + 2.0 / 3.0) * grid.spacing[1];
  for (const double height : heights) CHECK(height == Approx(expected).epsilon(1e-12));
}

TEST_CASE("diagnostics: a rising bubble is one track with its rise velocity", "[unit][diagnostics]") {
  diagnostics::BubbleTracker tracker;
  for (int frame = 0; frame < 6; ++frame) {
    const double time = 0.01 * frame;
    // Two bubbles 60 mm apart, rising at 0.5 and 0.3 m/s.
    const CellField field = bed_with_discs(0.3, {{0.06, 0.05 + 0.5 * time, 0.015}, {0.14, 0.05 + 0.3 * time, 0.015}});
    tracker.add_frame(time, diagnostics::find_bubbles(grid, field));
  }
  REQUIRE(tracker.tracks().size() == 2);
  const diagnostics::BubbleTrack& left =
      tracker.tracks()[0].states[0].centroid[0] < 0.1 ? tracker.tracks()[0] : tracker.tracks()[1];
  const diagnostics::BubbleTrack& right = &left == &tracker.tracks()[0] ? tracker.tracks()[1] : tracker.tracks()[0];
  CHECK(left.times.size() == 6);
  CHECK(right.times.size() == 6);
  // The staircase centroid moves in steps of cells: the fitted slope is within 15 % over 25 mm of rise.
  CHECK(diagnostics::rise_velocity(left) == Approx(0.5).epsilon(0.15));
  CHECK(diagnostics::rise_velocity(right) == Approx(0.3).epsilon(0.15));
  // A frame without bubbles ends both tracks (erupted).
  tracker.add_frame(0.06, {});
  CHECK_FALSE(tracker.tracks()[0].is_open);
  CHECK_FALSE(tracker.tracks()[1].is_open);
}
