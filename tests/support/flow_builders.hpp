// Builders for the gas-solver tests: boundary sets, uniform fields and a steady solve.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "flow/gas_solver.hpp"

namespace freeboard::testing {

// Every side a no-slip wall at rest.
inline flow::BoundarySet closed_box() { return {}; }

// Periodic along `axis` on both sides.
inline void make_periodic(flow::BoundarySet& boundaries, Axis axis) {
  boundaries.at(axis, flow::Side::low).kind = flow::BoundaryKind::periodic;
  boundaries.at(axis, flow::Side::high).kind = flow::BoundaryKind::periodic;
}

// A gas of density 1 kg/m^3 and viscosity `viscosity` that does not compress.
inline flow::GasProperties incompressible_gas(double viscosity, double density = 1.0) {
  flow::GasProperties gas;
  gas.equation_of_state = flow::EquationOfState::incompressible;
  gas.viscosity = viscosity;
  gas.density = density;
  return gas;
}

// Tight tolerances for verification against analytic solutions, direct linear solves. The mass
// tolerance sits two decades above where the round-off of an absolute pressure of 1e5 Pa stalls it.
inline flow::FlowSettings tight_settings() {
  flow::FlowSettings settings;
  settings.mass_tolerance = 1e-10;
  settings.momentum_tolerance = 1e-12;
  settings.max_outer_iterations = 2000;
  settings.velocity_relaxation = 0.9;
  settings.pressure_relaxation = 0.9;
  settings.cfl_limit = std::numeric_limits<double>::infinity();  // steady solves take huge steps
  // Huge steps remove the transient term that makes momentum diagonally dominant: factorise.
  settings.linear_solver = flow::LinearSolverKind::direct;
  return settings;
}

// Tolerances for a gas at rest: the momentum balance -eps grad p + eps rho g of a resting gas cannot
// close below the round-off of an absolute pressure of 1e5 Pa (about 1e-11 of the pressure force).
inline flow::FlowSettings resting_settings() {
  flow::FlowSettings settings = tight_settings();
  settings.mass_tolerance = 1e-6;
  settings.momentum_tolerance = 1e-9;
  return settings;
}

// A field of constant value on `grid`.
inline CellField uniform_cells(const StaggeredGrid& grid, double value) { return CellField(grid, value); }

// Largest |value| over the interior faces of every axis.
inline double largest_velocity(const flow::FlowState& state) {
  double largest = 0.0;
  for (Axis axis : all_axes)
    for_each_interior(state.velocity[axis].layout,
                      [&](const Index3& face) { largest = std::max(largest, std::fabs(state.velocity[axis](face))); });
  return largest;
}

}  // namespace freeboard::testing
