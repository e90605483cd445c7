// GasSolver: one implicit time step of the volume-averaged gas, by SIMPLE or SIMPLEC outer iterations.
//
// Per step (docs/model.md §14): take the new void fraction eps^(n+1) and interphase terms as given, set the
// boundary velocities at t^(n+1), then repeat until the normalised mass and momentum residuals are
// below the case's tolerances: (1) face mass fluxes from the latest iterate, (2) momentum predictor of
// each component, (3) pressure correction, (4) correct p, u, rho. Backward Euler, or BDF2 from the
// second step on. The step ends with a health check: NaN, non-convergence and a Courant number above the
// limit throw SolverError naming the step, the location and the value. The solver knows fields only;
// the void fraction and the interphase momentum come in as core fields (flow/flow_state.hpp).
#pragma once

#include <array>
#include <string>

#include "flow/boundary_conditions.hpp"
#include "flow/flow_settings.hpp"
#include "flow/flow_state.hpp"
#include "flow/gas_properties.hpp"
#include "flow/linear_system.hpp"
#include "flow/pressure_correction.hpp"

namespace freeboard::flow {

struct MomentumContext;
struct MomentumResidual;

struct FlowStepReport {
  int outer_iterations = 0;
  double mass_residual = 0.0;        // normalised, of the last predictor (what convergence tested)
  double momentum_residual = 0.0;    // normalised, of the last predictor
  double final_mass_residual = 0.0;  // normalised, after the last correction
  double courant_number = 0.0;       // largest |u| dt / dx over the faces
  int linear_iterations = 0;         // iterative solvers: summed over the step
  // Wall time of the phases of the step [s].
  double momentum_assembly_seconds = 0.0;
  double momentum_solve_seconds = 0.0;
  double pressure_assembly_seconds = 0.0;
  double pressure_solve_seconds = 0.0;
  double total_seconds = 0.0;
};

class GasSolver {
 public:
  GasSolver(const StaggeredGrid& grid, const GasProperties& gas, const BoundarySet& boundaries,
            const FlowSettings& settings, const Vec3& gravity);

  // Starts from `pressure` and `void_fraction` (interior values are read) with the gas velocity
  // `velocity` [m/s] on every face (at rest by default), the boundary faces then taking their
  // boundary velocities at `time`.
  void initialise(const CellField& pressure, const CellField& void_fraction, double time = 0.0,
                  const Vec3& velocity = {});

  // Advances by `time_step` [s] to the void fraction `void_fraction` (interior values are read) with
  // the interphase momentum `interphase`. Throws SolverError on NaN, non-convergence or CFL.
  FlowStepReport step(double time_step, const CellField& void_fraction, const InterphaseMomentum& interphase);

  const FlowState& state() const { return m_state; }
  FlowState& state() { return m_state; }
  const StaggeredGrid& grid() const { return m_grid; }
  const BoundarySet& boundaries() const { return m_boundaries; }
  const GasProperties& gas() const { return m_gas; }

 private:
  // Normalised residual of mass, with the floor that lets a gas at rest converge at round-off.
  double normalised_mass_residual(const MassResidual& residual, double time_step) const;
  // Throws on NaN or a Courant number above the limit; records the largest Courant number.
  void check_health(FlowStepReport& report, double time_step) const;
  std::string step_label() const;
  // Throws SolverError naming the first row of `system` with a NaN or infinite entry.
  void check_finite(const LinearSystem& system, const UnknownNumbering& numbering, const std::string& what) const;

  // The steps of `step`; OuterIterationWork holds the coefficients and the solution vector they share.
  struct OuterIterationWork;
  void advance_time_levels(const CellField& void_fraction, const InterphaseMomentum& interphase, double new_time);
  MomentumResidual predict_momentum(const MomentumContext& context, OuterIterationWork& work, FlowStepReport& report);
  MassResidual assemble_pressure_step(const TimeDerivative& derivative, double time_step,
                                      const MomentumResidual& momentum, OuterIterationWork& work,
                                      FlowStepReport& report);
  void correct_pressure(OuterIterationWork& work, FlowStepReport& report);

  StaggeredGrid m_grid;
  GasProperties m_gas;
  BoundarySet m_boundaries;
  FlowSettings m_settings;
  Vec3 m_gravity;
  FlowNumbering m_numbering;
  FlowState m_state;
  std::array<LinearSolver, 3> m_momentum_solvers;
  LinearSolver m_pressure_solver;
  LinearSystem m_system;
};

// The discrete hydrostatic pressure in every interior cell: p_E - p_P = rho_f g_a dx between neighbours,
// with rho = p M / RT (barometric) or constant, anchored at `reference_pressure` in the ghost of an outlet
// side normal to gravity (or at the lowest cell when there is none). Gravity must lie along one axis.
CellField hydrostatic_pressure(const StaggeredGrid& grid, const GasProperties& gas, const BoundarySet& boundaries,
                               const Vec3& gravity, double reference_pressure);

}  // namespace freeboard::flow
