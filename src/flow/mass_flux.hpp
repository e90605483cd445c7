// Face mass fluxes and the cell mass balance of the volume-averaged continuity equation.
//
//   F_f = (eps rho)_f u_f A_f  [kg/s],  (eps rho)_f = ((eps rho)_P + (eps rho)_E) / 2   (docs/model.md §11),
//   imbalance_P = [c0 (eps rho)_P - c1 (eps rho)^n_P + c2 (eps rho)^(n-1)_P] V / dt + sum_faces (+/-) F_f,
// with (c0, c1, c2) = (1, 1, 0) for backward Euler and (3/2, 2, 1/2) for BDF2 (reference paper eq. 3).
// The same face average is used by the momentum convection and the pressure correction, so the mass
// that the pressure correction conserves is the mass that the momentum equation transports.
#pragma once

#include "core/grid_field.hpp"
#include "flow/boundary_conditions.hpp"
#include "flow/flow_state.hpp"

namespace freeboard::flow {

// Coefficients of d/dt over three time levels: c0 x^(n+1) - c1 x^n + c2 x^(n-1), divided by dt.
struct TimeDerivative {
  double current = 1.0;
  double previous = 1.0;
  double before_previous = 0.0;
};

// (eps rho) averaged to face `face` of axis `axis` [kg/m^3].
inline double face_void_density(const CellField& void_density, Axis axis, const Index3& face) {
  return 0.5 * (void_density(shifted(face, axis, -1)) + void_density(face));
}

// Recomputes every stored face mass flux from `state.void_density` and `state.velocity`.
void compute_mass_fluxes(FlowState& state, const StaggeredGrid& grid, const BoundarySet& boundaries);

// Mass imbalance of cell `cell` [kg/s] (positive: more leaves or accumulates than the fluxes bring).
double cell_mass_imbalance(const FlowState& state, const StaggeredGrid& grid, const TimeDerivative& derivative,
                           double time_step, const Index3& cell);

// Mass flow into the domain through its non-periodic boundary faces [kg/s] (outflow counts negative).
double net_boundary_inflow(const FlowState& state, const StaggeredGrid& grid, const BoundarySet& boundaries);

// Mass flow entering through boundary faces only where it enters [kg/s].
double boundary_inflow(const FlowState& state, const StaggeredGrid& grid, const BoundarySet& boundaries);

// Gas mass in the domain, sum of eps rho V over interior cells [kg].
double gas_mass(const FlowState& state, const StaggeredGrid& grid);

}  // namespace freeboard::flow
