// The pressure-correction equation of SIMPLE/SIMPLEC with void fraction and compressibility, and the
// correction of pressure, velocity and density it yields (docs/model.md §14).
//
// Velocity correction u'_f = d_f (p'_P - p'_E) with d_f = eps_f A_f / a_f (SIMPLE) or
// eps_f A_f / (a_f - sum a_nb) (SIMPLEC), a_f the relaxed momentum diagonal. Substituting it and
// rho' = psi alpha_p p' (psi = M / RT) into the cell mass balance gives
//   a_P p'_P = sum a_nb p'_nb - imbalance_P,   a_nb = (eps rho)_f d_f A_f,
//   a_P = sum a_nb + alpha_p c0 eps_P psi V / dt,
// symmetric and positive definite: the outlet (p' = 0 in its ghost), the compressibility term, or for a
// closed incompressible box one pinned cell removes the constant null space. Then p = p* + alpha_p p',
// u = u* + u' on every unknown face, rho = p M / RT.
#pragma once

#include <array>
#include <vector>

#include "flow/boundary_conditions.hpp"
#include "flow/flow_settings.hpp"
#include "flow/flow_state.hpp"
#include "flow/gas_properties.hpp"
#include "flow/linear_system.hpp"
#include "flow/mass_flux.hpp"
#include "flow/momentum_equation.hpp"
#include "flow/unknown_numbering.hpp"

namespace freeboard::flow {

// Numberings of the unknowns: cells (pressure) and the faces of each axis (velocity components).
struct FlowNumbering {
  UnknownNumbering cells;
  std::array<UnknownNumbering, 3> faces;
  int pinned_cell_row = -1;  // row fixed at p' = 0, or -1 when the system is definite without it
};

// d_f of every unknown face of axis `axis`, by row [m^3 s/kg... = m s]: eps_f A_f over the momentum diagonal.
std::vector<double> velocity_correction_coefficients(const FlowState& state, const StaggeredGrid& grid,
                                                     const FlowSettings& settings, Axis axis,
                                                     const UnknownNumbering& numbering,
                                                     const MomentumCoefficients& coefficients);

struct MassResidual {
  double absolute = 0.0;  // sum over cells |imbalance| [kg/s]
  double largest = 0.0;   // the largest |imbalance| [kg/s]
  Index3 largest_cell = {0, 0, 0};
};

// Assembles the pressure correction from the current state (u*, rho*) into `system`.
MassResidual assemble_pressure_correction(const FlowState& state, const StaggeredGrid& grid, const GasProperties& gas,
                                          const FlowSettings& settings, const FlowNumbering& numbering,
                                          const std::array<std::vector<double>, 3>& correction_coefficients,
                                          const TimeDerivative& derivative, double time_step, LinearSystem& system);

// Mass balance of every cell of the current state (no assembly).
MassResidual mass_residual(const FlowState& state, const StaggeredGrid& grid, const TimeDerivative& derivative,
                           double time_step);

// Applies the solved correction `pressure_correction` (by cell row) to pressure, velocity and density.
void apply_pressure_correction(FlowState& state, const StaggeredGrid& grid, const BoundarySet& boundaries,
                               const GasProperties& gas, const FlowSettings& settings, const FlowNumbering& numbering,
                               const std::array<std::vector<double>, 3>& correction_coefficients,
                               const Eigen::VectorXd& pressure_correction);

// Density and eps rho everywhere (ghosts included) from the pressure and the void fraction.
void update_density(FlowState& state, const GasProperties& gas);

}  // namespace freeboard::flow
