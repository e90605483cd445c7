// The lid-driven square cavity solved by the gas solver: Ghia's benchmark for the flow verification
// (tests/verification/flow_cavity_test.cpp) and the vortex detector (vortex_cavity_test.cpp).
//
// A unit square [0, 1]^2 of incompressible gas (rho = 1 kg/m^3, mu = 1/Re Pa s), no-slip walls, the lid
// y = 1 sliding at U = 1 m/s along x; one cell through the thickness between free-slip z walls, so the
// flow is two-dimensional. The steady state is reached in one backward-Euler step of 1e12 s (the
// flow test's header says why).
#pragma once

#include <chrono>

#include "support/flow_builders.hpp"

namespace freeboard::testing {

constexpr double lid_speed = 1.0;       // U [m/s]
constexpr double cavity_size = 1.0;     // L [m]
constexpr double cavity_density = 1.0;  // rho [kg/m^3]

struct CavitySolution {
  StaggeredGrid grid;
  flow::FlowState state;
  int outer_iterations = 0;
  double seconds = 0.0;
};

// The steady cavity on n x n cells at Reynolds number U L rho / mu = `reynolds_number`.
inline CavitySolution solve_lid_driven_cavity(int n, double reynolds_number) {
  const auto start = std::chrono::steady_clock::now();
  const StaggeredGrid grid = StaggeredGrid::box({n, n, 1}, Vec3{{cavity_size, cavity_size, cavity_size / n}});
  flow::BoundarySet boundaries = closed_box();
  boundaries.at(Axis::z, flow::Side::low).slip = flow::WallSlip::free_slip;
  boundaries.at(Axis::z, flow::Side::high).slip = flow::WallSlip::free_slip;
  boundaries.at(Axis::y, flow::Side::high).wall_velocity = Vec3{{lid_speed, 0.0, 0.0}};

  flow::FlowSettings settings = tight_settings();
  settings.convection = TvdLimiter::van_leer;
  // SIMPLEC at 0.9/0.9 took the fewest outer iterations of the pairs tried (SIMPLE at 0.7/0.3: 375
  // against 202 on 32 x 32 at Re = 100; SIMPLEC at 0.97/0.97 or 0.9/0.5: 1.6 to 2.6 times as many).
  settings.coupling = flow::PressureCoupling::simplec;
  settings.velocity_relaxation = 0.9;
  settings.pressure_relaxation = 0.9;
  // Tightening both tolerances to 1e-8 moves the deviations from Ghia by 1e-4 of U.
  settings.mass_tolerance = 1e-6;
  settings.momentum_tolerance = 1e-6;
  settings.max_outer_iterations = 2000;
  // One huge step changes the pressure-correction matrix much between outer iterations: refactorise
  // each time (frozen: 436 instead of 307 iterations at Re = 400), which also balances every cell exactly.
  settings.freeze_pressure_matrix = false;

  const double viscosity = cavity_density * lid_speed * cavity_size / reynolds_number;  // mu = rho U L / Re
  flow::GasSolver solver(grid, incompressible_gas(viscosity, cavity_density), boundaries, settings, Vec3{});
  solver.initialise(uniform_cells(grid, 0.0), uniform_cells(grid, 1.0));
  const flow::FlowStepReport report = solver.step(1e12, uniform_cells(grid, 1.0), flow::InterphaseMomentum(grid));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {grid, solver.state(), report.outer_iterations, seconds};
}

}  // namespace freeboard::testing
