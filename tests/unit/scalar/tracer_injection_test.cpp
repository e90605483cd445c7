// Tracer injection: the faces of a patch on a side carry its mass fraction while it is active, every
// other face none; a later patch overrides an earlier one where they overlap.
#include <catch2/catch.hpp>

#include "scalar/tracer_injection.hpp"

using namespace freeboard;

namespace {

// 10 x 4 x 2 cells of 1 cm: the bottom faces' centres lie at x = 0.5, 1.5, ... cm.
const StaggeredGrid grid = StaggeredGrid::box({10, 4, 2}, {{0.1, 0.04, 0.02}});

scalar::TracerInjection orifice(double from_x, double to_x, double mass_fraction, double start = 0.0,
                                double stop = 1e4) {
  scalar::TracerInjection injection;
  injection.from = {{from_x, 0.0, 0.0}};
  injection.to = {{to_x, 0.0, 0.02}};
  injection.mass_fraction = mass_fraction;
  injection.start_time = start;
  injection.stop_time = stop;
  return injection;
}

}  // namespace

TEST_CASE("scalar: an injection marks the faces of its patch while it is active", "[unit][scalar]") {
  FaceVector values(grid, -1.0);
  // Faces with centres in [3 cm, 6 cm): x = 3.5, 4.5, 5.5 cm, i.e. faces 3, 4, 5.
  scalar::fill_inflow_mass_fraction(grid, {orifice(0.03, 0.06, 0.7, 0.1, 0.2)}, 0.15, values);
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 10; ++i) CHECK(values[Axis::y]({i, 0, k}) == ((i >= 3 && i < 6) ? 0.7 : 0.0));
  CHECK(values[Axis::y]({4, 4, 0}) == 0.0);  // the top side is another side
  CHECK(values[Axis::x]({0, 1, 0}) == 0.0);  // every other face is reset
  scalar::fill_inflow_mass_fraction(grid, {orifice(0.03, 0.06, 0.7, 0.1, 0.2)}, 0.2, values);
  CHECK(values[Axis::y]({4, 0, 0}) == 0.0);  // stopped: stop_time is exclusive
  scalar::fill_inflow_mass_fraction(grid, {orifice(0.03, 0.06, 0.7, 0.1, 0.2)}, 0.1, values);
  CHECK(values[Axis::y]({4, 0, 0}) == 0.7);  // started: start_time is inclusive
}

TEST_CASE("scalar: a later injection overrides an earlier one, on its own side", "[unit][scalar]") {
  FaceVector values(grid, 0.0);
  scalar::TracerInjection top = orifice(0.0, 0.1, 0.25);
  top.is_high_side = true;
  scalar::fill_inflow_mass_fraction(grid, {orifice(0.0, 0.1, 1.0), orifice(0.02, 0.04, 0.5), top}, 0.0, values);
  CHECK(values[Axis::y]({1, 0, 1}) == 1.0);
  CHECK(values[Axis::y]({2, 0, 1}) == 0.5);
  CHECK(values[Axis::y]({3, 0, 1}) == 0.5);
  CHECK(values[Axis::y]({4, 0, 1}) == 1.0);
  CHECK(values[Axis::y]({7, 4, 0}) == 0.25);
}
