// Gas mass conservation while the void fraction changes every step.
//
// Integrating the continuity equation d(eps rho)/dt + div(eps rho u) = 0 (reference paper eq. 3) over the
// domain: the gas mass M = sum eps rho V changes exactly by the net boundary inflow. A bubble of
// eps -> 1 rises through a bed of eps = 0.45 above a distributor and a jet, so eps^(n+1) differs from
// eps^n in every step and the pressure correction must absorb the d(eps rho)/dt source. The discrete
// statement for backward Euler is (M^(n+1) - M^n) / dt = inflow^(n+1), for BDF2
// (3/2 M^(n+1) - 2 M^n + 1/2 M^(n-1)) / dt = inflow^(n+1); both must hold to the solver's mass tolerance
// (relative to the inflow) at every step. The same runs on a three-dimensional grid (four cells through
// the thickness, the jet through the middle two) so that the z momentum and z fluxes take part.
#include <cmath>
#include <vector>

#include "flow/mass_flux.hpp"
#include "support/approx.hpp"
#include "support/flow_builders.hpp"

using namespace freeboard;
using namespace freeboard::flow;

namespace {

// A smooth bubble whose centre rises at 0.5 m/s from y = 30 mm while its radius grows from 10 mm at
// 5 mm/ms, so the gas volume of the domain grows and its mass with it.
CellField rising_bubble(const StaggeredGrid& grid, double time) {
  const double radius = 0.01 + 5.0 * time;
  CellField void_fraction(grid, 0.45);
  const double centre_x = 0.5 * grid.length_along(Axis::x);
  const double centre_y = 0.03 + 0.5 * time;
  for_each_interior(void_fraction.layout, [&](const Index3& cell) {
    const Vec3 at = grid.cell_centre(cell);
    const double distance_squared = std::pow(at[0] - centre_x, 2) + std::pow(at[1] - centre_y, 2);
    void_fraction(cell) = 0.45 + 0.55 * std::exp(-distance_squared / (radius * radius));
  });
  return void_fraction;
}

BoundarySet jetted_bed_boundaries(const StaggeredGrid& grid, double jet_depth_fraction) {
  BoundarySet boundaries;
  // Free-slip front and back for the slab; no-slip in 3D, where the gas resolves the thickness.
  const WallSlip front_and_back = grid.cells_along(Axis::z) == 1 ? WallSlip::free_slip : WallSlip::no_slip;
  boundaries.at(Axis::z, Side::low).slip = front_and_back;
  boundaries.at(Axis::z, Side::high).slip = front_and_back;
  BoundaryCondition& inflow = boundaries.at(Axis::y, Side::low);
  inflow.kind = BoundaryKind::inflow;
  const double width = grid.length_along(Axis::x);
  inflow.segments.push_back({Vec3{{0.0, 0.0, 0.0}}, Vec3{{width, 1.0, 1.0}}, 0.665, 0.0, 0.0});
  // The three central columns, ramped in over 1 ms so that the jet starts inside the run.
  const double orifice = 3.0 * grid.spacing_along(Axis::x);
  const double depth = grid.length_along(Axis::z);
  const double jet_from_z = 0.5 * depth * (1.0 - jet_depth_fraction), jet_to_z = depth - jet_from_z;
  inflow.segments.push_back({Vec3{{0.5 * (width - orifice), 0.0, jet_from_z}},
                             Vec3{{0.5 * (width + orifice), 1.0, jet_to_z}}, 3.64, 2e-4, 1e-3});
  boundaries.at(Axis::y, Side::high).kind = BoundaryKind::outlet;
  return boundaries;
}

void check_conservation(TimeScheme scheme, int n_depth) {
  // The paper's cell size (3.28 x 3.6 mm, 9.6 mm deep) on a 15 x 30 window, n_depth cells deep.
  const StaggeredGrid grid = StaggeredGrid::box({15, 30, n_depth}, Vec3{{15 * 3.2803e-3, 30 * 3.6e-3, 9.6e-3}});
  const BoundarySet boundaries = jetted_bed_boundaries(grid, n_depth == 1 ? 1.0 : 0.5);
  FlowSettings settings;  // the defaults: mass tolerance 1e-6
  settings.time_scheme = scheme;
  const GasProperties gas;  // air, ideal gas
  const Vec3 gravity{{0.0, -9.81, 0.0}};
  GasSolver solver(grid, gas, boundaries, settings, gravity);
  solver.initialise(hydrostatic_pressure(grid, gas, boundaries, gravity, 101325.0), rising_bubble(grid, 0.0));
  const InterphaseMomentum no_exchange(grid);
  const double time_step = 1e-4;
  std::vector<double> mass = {gas_mass(solver.state(), grid)};
  double largest_relative_error = 0.0;
  double largest_relative_rate = 0.0;
  for (int step = 1; step <= 30; ++step) {
    const FlowStepReport report = solver.step(time_step, rising_bubble(grid, step * time_step), no_exchange);
    mass.push_back(gas_mass(solver.state(), grid));
    const bool second_order = scheme == TimeScheme::bdf2 && step > 1;
    const std::size_t n = mass.size() - 1;
    const double rate = second_order ? (1.5 * mass[n] - 2.0 * mass[n - 1] + 0.5 * mass[n - 2]) / time_step
                                     : (mass[n] - mass[n - 1]) / time_step;
    const double inflow = net_boundary_inflow(solver.state(), grid, boundaries);
    const double reference = boundary_inflow(solver.state(), grid, boundaries);
    const double relative_error = std::fabs(rate - inflow) / reference;
    largest_relative_error = std::max(largest_relative_error, relative_error);
    largest_relative_rate = std::max(largest_relative_rate, std::fabs(rate) / reference);
    INFO("step " << step << ": dM/dt = " << rate << " kg/s, net inflow " << inflow << " kg/s, outer iterations "
                 << report.outer_iterations);
    // The change of mass is a real signal here: eps changes by up to 3 % per step in the bubble.
    // Conservation holds to the mass tolerance of the converged step (a sum of |imbalance| bounds it).
    CHECK(relative_error <= settings.mass_tolerance);
  }
  // The test has teeth: the mass really changes, by a rate four decades above the tolerance, so a
  // solver that dropped d(eps rho)/dt from the pressure correction would fail it.
  INFO("largest |dM/dt| / inflow " << largest_relative_rate << ", largest conservation error "
                                   << largest_relative_error);
  CHECK(largest_relative_rate > 1e4 * settings.mass_tolerance);
}

}  // namespace

TEST_CASE("gas mass changes by the net inflow at every backward-Euler step", "[flow][verification]") {
  check_conservation(TimeScheme::backward_euler, 1);
}

TEST_CASE("gas mass changes by the net inflow at every BDF2 step", "[flow][verification]") {
  check_conservation(TimeScheme::bdf2, 1);
}

TEST_CASE("gas mass changes by the net inflow at every step on a 3D grid", "[flow][verification]") {
  check_conservation(TimeScheme::backward_euler, 4);
}
