// Gas at rest under gravity in a box with a pressure outlet on top, through a strongly non-uniform but
// steady void fraction (a checkerboard of 0.35 and 0.95).
//
// Model A (reference paper eq. 4) at rest reads eps (-grad p + rho g) = 0: the equilibrium pressure is
// hydrostatic whatever eps is, p = p_out + rho g (H - y) for an incompressible gas and the barometric
// p = p_out exp(psi g (H - y)), psi = M / RT, for the ideal gas. A solver that weights the pressure
// gradient and gravity differently by eps, or mixes face and cell densities, drives a spurious flow
// through the checkerboard. The barometric column is 1000 m tall so that it differs from a linear
// profile by 0.6 %. The outlet pressure is held at the centre of the ghost cell above the outlet face
// (the MFiX pressure-outlet convention), so the analytic profiles are anchored there, at H + dy/2.
#include <cmath>

#include "support/approx.hpp"
#include "support/flow_builders.hpp"

using namespace freeboard;
using namespace freeboard::flow;
using freeboard::testing::approx;

namespace {

constexpr double outlet_pressure = 101325.0;
const Vec3 gravity{{0.0, -9.81, 0.0}};

BoundarySet box_with_outlet_on_top() {
  BoundarySet boundaries = testing::closed_box();
  boundaries.at(Axis::y, Side::high).kind = BoundaryKind::outlet;
  boundaries.at(Axis::y, Side::high).pressure = outlet_pressure;
  boundaries.at(Axis::z, Side::low).slip = WallSlip::free_slip;
  boundaries.at(Axis::z, Side::high).slip = WallSlip::free_slip;
  return boundaries;
}

CellField checkerboard(const StaggeredGrid& grid) {
  CellField void_fraction(grid, 1.0);
  for_each_interior(void_fraction.layout,
                    [&](const Index3& cell) { void_fraction(cell) = (cell[0] + cell[1]) % 2 == 0 ? 0.35 : 0.95; });
  return void_fraction;
}

}  // namespace

TEST_CASE("an incompressible gas at rest is hydrostatic through a checkerboard void fraction", "[flow][verification]") {
  const StaggeredGrid grid = StaggeredGrid::box({8, 16, 1}, Vec3{{0.1, 0.2, 0.01}});
  const BoundarySet boundaries = box_with_outlet_on_top();
  const GasProperties gas = testing::incompressible_gas(1.8e-5, 1.2);
  GasSolver solver(grid, gas, boundaries, testing::resting_settings(), gravity);
  const CellField void_fraction = checkerboard(grid);
  // Start from a uniform pressure: the first step must find the hydrostatic one.
  solver.initialise(testing::uniform_cells(grid, outlet_pressure), void_fraction);
  const InterphaseMomentum no_exchange(grid);
  for (int step = 0; step < 5; ++step) solver.step(1e-3, void_fraction, no_exchange);

  // The bound: a resting gas stays at rest to 1e-10 m/s.
  CHECK(testing::largest_velocity(solver.state()) < 1e-10);
  const double anchor = grid.length_along(Axis::y) + 0.5 * grid.spacing_along(Axis::y);
  for_each_interior(solver.state().pressure.layout, [&](const Index3& cell) {
    const double y = grid.cell_centre(cell)[1];
    // The discrete balance is exact for a linear profile: round-off of 1e5 Pa (1e-9 Pa).
    CHECK(solver.state().pressure(cell) == approx(outlet_pressure + gas.density * 9.81 * (anchor - y), 1e-7, 0.0));
  });
}

TEST_CASE("an ideal gas at rest is barometric through a checkerboard void fraction", "[flow][verification]") {
  const StaggeredGrid grid = StaggeredGrid::box({6, 20, 1}, Vec3{{100.0, 1000.0, 10.0}});
  const BoundarySet boundaries = box_with_outlet_on_top();
  GasProperties gas;  // air as an ideal gas at 298.15 K
  GasSolver solver(grid, gas, boundaries, testing::resting_settings(), gravity);
  const CellField void_fraction = checkerboard(grid);
  solver.initialise(hydrostatic_pressure(grid, gas, boundaries, gravity, outlet_pressure), void_fraction);
  const InterphaseMomentum no_exchange(grid);
  for (int step = 0; step < 10; ++step) solver.step(1.0, void_fraction, no_exchange);

  CHECK(testing::largest_velocity(solver.state()) < 1e-10);
  const double anchor = grid.length_along(Axis::y) + 0.5 * grid.spacing_along(Axis::y);
  const double psi = gas.compressibility();
  double top_to_bottom_ratio = 0.0;
  for_each_interior(solver.state().pressure.layout, [&](const Index3& cell) {
    const double y = grid.cell_centre(cell)[1];
    const double barometric = outlet_pressure * std::exp(psi * 9.81 * (anchor - y));
    // The trapezoidal density average errs by (psi g dy)^3 / 12 per cell, 3e-7 over the column; a
    // linear (incompressible) profile would be 6e-3 off.
    CHECK(solver.state().pressure(cell) == approx(barometric, 0.0, 1e-6));
    if (cell == Index3{0, 0, 0}) top_to_bottom_ratio = solver.state().pressure(cell) / outlet_pressure;
  });
  // The column is tall enough to tell exponential from linear: the bottom is 12 % above the outlet pressure.
  CHECK(top_to_bottom_ratio == approx(std::exp(psi * 9.81 * (anchor - 25.0)), 0.0, 1e-6));
}
