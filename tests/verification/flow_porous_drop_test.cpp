// Steady gas flow through a fixed porous column: a prescribed void fraction eps = 0.4 and interphase
// coefficient beta with the particles at rest.
//
// Model A (reference paper eq. 4, docs/model.md §9) for plug flow of superficial velocity U = eps u:
//   0 = -eps dp/dy - beta u + eps rho g_y   =>   -dp/dy = beta U / eps^2 + rho g,
// so over the height H the pressure drops by (beta U / eps^2 + rho g) H. With beta = 3500 kg/(m^3 s),
// U = 0.665 m/s (the Beetstra U_mf of docs/model.md §23) and H = 0.2 m this is 2910 Pa, about the weight
// of the reference bed: the balance that fluidises it. Free-slip side walls keep the flow a plug.
#include "support/approx.hpp"
#include "support/flow_builders.hpp"

using namespace freeboard;
using namespace freeboard::flow;
using freeboard::testing::approx;

TEST_CASE("the pressure drop across a fixed porous column is the Model A drag balance", "[flow][verification]") {
  const double superficial_velocity = 0.665;
  const double void_fraction_value = 0.4;
  const double beta = 3500.0;
  const double outlet_pressure = 101325.0;
  const StaggeredGrid grid = StaggeredGrid::box({4, 20, 1}, Vec3{{0.02, 0.2, 0.0096}});
  BoundarySet boundaries;
  for (Axis axis : {Axis::x, Axis::z})
    for (Side side : {Side::low, Side::high}) boundaries.at(axis, side).slip = WallSlip::free_slip;
  BoundaryCondition& inflow = boundaries.at(Axis::y, Side::low);
  inflow.kind = BoundaryKind::inflow;
  inflow.segments.push_back({Vec3{{0.0, 0.0, 0.0}}, Vec3{{1.0, 1.0, 1.0}}, superficial_velocity, 0.0, 0.0});
  boundaries.at(Axis::y, Side::high).kind = BoundaryKind::outlet;
  boundaries.at(Axis::y, Side::high).pressure = outlet_pressure;

  const GasProperties gas = testing::incompressible_gas(1.8e-5, 1.1445);
  const Vec3 gravity{{0.0, -9.81, 0.0}};
  GasSolver solver(grid, gas, boundaries, testing::tight_settings(), gravity);
  const CellField void_fraction = testing::uniform_cells(grid, void_fraction_value);
  solver.initialise(testing::uniform_cells(grid, outlet_pressure), void_fraction);
  InterphaseMomentum exchange(grid);
  for (FaceField& coefficient : exchange.implicit_coefficient.component)
    std::fill(coefficient.values.begin(), coefficient.values.end(), beta);
  for (int step = 0; step < 3; ++step) solver.step(1.0, void_fraction, exchange);

  const double gradient =
      beta * superficial_velocity / (void_fraction_value * void_fraction_value) + gas.density * 9.81;
  // The outlet pressure sits at the ghost cell centre, half a cell above the outlet face.
  const double height = grid.length_along(Axis::y) + 0.5 * grid.spacing_along(Axis::y);
  for_each_interior(solver.state().pressure.layout, [&](const Index3& cell) {
    const double y = grid.cell_centre(cell)[1];
    // Plug flow makes the discrete balance exact: round-off of 1e5 Pa.
    CHECK(solver.state().pressure(cell) == approx(outlet_pressure + gradient * (height - y), 1e-7, 0.0));
  });
  const double drop = solver.state().pressure({0, 0, 0}) - outlet_pressure;
  // The drop over the column (bottom cell centre to outlet) is of the order of the bed weight.
  CHECK(drop == approx(gradient * (height - 0.5 * grid.spacing_along(Axis::y)), 1e-7, 0.0));
  CHECK(gradient * grid.length_along(Axis::y) == approx(2910.0, 0.0, 0.01));
  // Interstitial velocity in the column is U / eps.
  CHECK(solver.state().velocity[Axis::y]({1, 10, 0}) ==
        approx(superficial_velocity / void_fraction_value, 1e-12, 1e-12));
}
