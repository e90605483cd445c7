// GasSolver: one gas step of SIMPLE or SIMPLEC outer iterations (docs/model.md §11-§14), the state
// set-up and the residual and finiteness checks around them.
#include "flow/gas_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/wall_clock.hpp"
#include "flow/boundary_fill.hpp"
#include "flow/mass_flux.hpp"
#include "flow/momentum_equation.hpp"

namespace freeboard::flow {

namespace {

// The smallest mass flow the residual is normalised by, as a fraction of the gas mass per step. It
// keeps the residual of a gas at rest finite; at the default tolerance 1e-6 it lets a resting gas gain
// or lose 1e-12 of its mass per step, far below anything the bed or a tracer notices, and above the
// 1e-14 where the round-off of an absolute pressure of 1e5 Pa stalls the outer iterations.
constexpr double resting_mass_floor = 1e-6;

std::string index_text(const Index3& at) {
  std::ostringstream text;
  text << "(" << at[0] << ", " << at[1] << ", " << at[2] << ")";
  return text.str();
}

// eps_f of every momentum control volume: the interphase's when it carries one, the mean of the two
// cells the face joins otherwise.
void set_face_void_fraction(FlowState& state, const InterphaseMomentum& interphase) {
  for (Axis axis : all_axes) {
    FaceField& face_void_fraction = state.face_void_fraction[axis];
    if (interphase.has_void_fraction()) {
      face_void_fraction.values = interphase.void_fraction[axis].values;
      continue;
    }
    for_each_interior(face_void_fraction.layout, [&](const Index3& face) {
      face_void_fraction(face) = 0.5 * (state.void_fraction(shifted(face, axis, -1)) + state.void_fraction(face));
    });
  }
}

}  // namespace

GasSolver::GasSolver(const StaggeredGrid& grid, const GasProperties& gas, const BoundarySet& boundaries,
                     const FlowSettings& settings, const Vec3& gravity)
    : m_grid(grid),
      m_gas(gas),
      m_boundaries(boundaries),
      m_settings(settings),
      m_gravity(gravity),
      m_state(grid, 101325.0, gas.density_at(101325.0)),
      m_momentum_solvers{LinearSolver(settings.linear_solver, false, settings.linear_tolerance),
                         LinearSolver(settings.linear_solver, false, settings.linear_tolerance),
                         LinearSolver(settings.linear_solver, false, settings.linear_tolerance)},
      m_pressure_solver(settings.linear_solver, true, settings.linear_tolerance) {
  check_boundaries(boundaries);
  m_numbering.cells = UnknownNumbering::for_cells(grid, boundaries);
  for (Axis axis : all_axes) m_numbering.faces[index(axis)] = UnknownNumbering::for_faces(grid, boundaries, axis);
  // Without an outlet an incompressible gas fixes pressure only up to a constant.
  if (!boundaries.has_outlet() && gas.compressibility() == 0.0) m_numbering.pinned_cell_row = 0;
}

void GasSolver::initialise(const CellField& pressure, const CellField& void_fraction, double time,
                           const Vec3& velocity) {
  for_each_interior(m_state.pressure.layout, [&](const Index3& cell) {
    m_state.pressure(cell) = pressure(cell);
    m_state.void_fraction(cell) = void_fraction(cell);
  });
  fill_cell_ghosts(m_state.pressure, m_boundaries, OutletGhost::outlet_pressure);
  fill_cell_ghosts(m_state.void_fraction, m_boundaries, OutletGhost::zero_gradient);
  update_density(m_state, m_gas);
  for (Axis axis : all_axes)
    std::fill(m_state.velocity[axis].values.begin(), m_state.velocity[axis].values.end(), velocity[index(axis)]);
  apply_boundary_velocities(m_state.velocity, m_state.void_fraction, m_grid, m_boundaries, time);
  fill_velocity_ghosts(m_state.velocity, m_boundaries);
  compute_mass_fluxes(m_state, m_grid, m_boundaries);
  m_state.previous_void_density = m_state.void_density;
  m_state.before_previous_void_density = m_state.void_density;
  m_state.previous_velocity = m_state.velocity;
  m_state.before_previous_velocity = m_state.velocity;
  m_state.time = time;
  m_state.n_steps = 0;
}

double GasSolver::normalised_mass_residual(const MassResidual& residual, double time_step) const {
  double throughput = 0.0;
  for (Axis axis : all_axes)
    for_each_interior(m_state.mass_flux[axis].layout,
                      [&](const Index3& face) { throughput += std::fabs(m_state.mass_flux[axis](face)); });
  const int longest = *std::max_element(m_grid.n_cells.begin(), m_grid.n_cells.end());
  // A typical mass flow through one cross-section, or the inflow, whichever is larger.
  const double reference = std::max({boundary_inflow(m_state, m_grid, m_boundaries), throughput / longest,
                                     resting_mass_floor * gas_mass(m_state, m_grid) / time_step});
  return residual.absolute / reference;
}

void GasSolver::check_finite(const LinearSystem& system, const UnknownNumbering& numbering,
                             const std::string& what) const {
  for (int row = 0; row < system.n_rows; ++row)
    FREEBOARD_CHECK(std::isfinite(system.right_hand_side[row]), SolverError,
                    step_label() << ": the " << what << index_text(numbering.index_of_row(row))
                                 << " has a NaN or infinite source (" << system.right_hand_side[row]
                                 << "): check the void fraction and interphase inputs there");
  for (const auto& entry : system.entries)
    FREEBOARD_CHECK(std::isfinite(entry.value()), SolverError,
                    step_label() << ": the " << what << index_text(numbering.index_of_row(entry.row()))
                                 << " has a NaN or infinite coefficient (" << entry.value() << ")");
}

std::string GasSolver::step_label() const {
  std::ostringstream text;
  text << "flow step " << m_state.n_steps + 1 << " (t = " << m_state.time << " s)";
  return text.str();
}

// The working arrays of the outer iterations of one step.
struct GasSolver::OuterIterationWork {
  std::array<MomentumCoefficients, 3> momentum;
  std::array<std::vector<double>, 3> correction;  // velocity-correction coefficients per component
  Eigen::VectorXd solution;
};

FlowStepReport GasSolver::step(double time_step, const CellField& void_fraction, const InterphaseMomentum& interphase) {
  const auto step_start = std::chrono::steady_clock::now();
  const bool second_order = m_settings.time_scheme == TimeScheme::bdf2 && m_state.n_steps > 0;
  const TimeDerivative derivative = second_order ? TimeDerivative{1.5, 2.0, 0.5} : TimeDerivative{1.0, 1.0, 0.0};

  // 1. The old levels, the new void fraction and the boundary velocities at t^(n+1).
  const double new_time = m_state.time + time_step;
  advance_time_levels(void_fraction, interphase, new_time);

  const MomentumContext momentum_context{m_grid,     m_boundaries, m_gas,     m_settings, m_state,
                                         interphase, m_gravity,    time_step, derivative};
  FlowStepReport report;
  OuterIterationWork work;
  MassResidual mass;
  bool has_converged = false;
  while (!has_converged && report.outer_iterations < m_settings.max_outer_iterations) {
    ++report.outer_iterations;
    // 2. Momentum predictor of each component with the mass fluxes of the latest iterate.
    const MomentumResidual momentum = predict_momentum(momentum_context, work, report);
    // 3. Pressure correction from the mass imbalance of the predicted fluxes.
    mass = assemble_pressure_step(derivative, time_step, momentum, work, report);
    has_converged =
        report.mass_residual <= m_settings.mass_tolerance && report.momentum_residual <= m_settings.momentum_tolerance;
    // 4. Correct pressure, velocity and density.
    correct_pressure(work, report);
  }
  FREEBOARD_CHECK(has_converged, SolverError,
                  step_label() << ": SIMPLE did not converge in " << m_settings.max_outer_iterations
                               << " outer iterations: normalised mass residual " << report.mass_residual
                               << " (tolerance " << m_settings.mass_tolerance << "), momentum residual "
                               << report.momentum_residual << " (tolerance " << m_settings.momentum_tolerance
                               << "); largest cell imbalance " << mass.largest << " kg/s in cell "
                               << index_text(mass.largest_cell));
  compute_mass_fluxes(m_state, m_grid, m_boundaries);
  report.final_mass_residual =
      normalised_mass_residual(mass_residual(m_state, m_grid, derivative, time_step), time_step);
  check_health(report, time_step);
  report.total_seconds = seconds_since(step_start);
  m_state.time = new_time;
  ++m_state.n_steps;
  return report;
}

void GasSolver::advance_time_levels(const CellField& void_fraction, const InterphaseMomentum& interphase,
                                    double new_time) {
  std::swap(m_state.before_previous_void_density, m_state.previous_void_density);
  m_state.previous_void_density = m_state.void_density;
  std::swap(m_state.before_previous_velocity, m_state.previous_velocity);
  m_state.previous_velocity = m_state.velocity;
  for_each_interior(m_state.void_fraction.layout,
                    [&](const Index3& cell) { m_state.void_fraction(cell) = void_fraction(cell); });
  fill_cell_ghosts(m_state.void_fraction, m_boundaries, OutletGhost::zero_gradient);
  set_face_void_fraction(m_state, interphase);
  update_density(m_state, m_gas);
  apply_boundary_velocities(m_state.velocity, m_state.void_fraction, m_grid, m_boundaries, new_time);
  fill_velocity_ghosts(m_state.velocity, m_boundaries);
}

MomentumResidual GasSolver::predict_momentum(const MomentumContext& context, OuterIterationWork& work,
                                             FlowStepReport& report) {
  auto phase_start = std::chrono::steady_clock::now();
  compute_mass_fluxes(m_state, m_grid, m_boundaries);
  MomentumResidual momentum;
  Eigen::VectorXd& solution = work.solution;
  for (Axis axis : all_axes) {
    const UnknownNumbering& faces = m_numbering.faces[index(axis)];
    if (faces.n_rows() == 0) continue;
    const MomentumResidual component = assemble_momentum(context, axis, faces, m_system, work.momentum[index(axis)]);
    momentum.absolute += component.absolute;
    momentum.scale += component.scale;
    FaceField& velocity = m_state.velocity[axis];
    solution.resize(faces.n_rows());
    for (int row = 0; row < faces.n_rows(); ++row) solution[row] = velocity(faces.index_of_row(row));
    report.momentum_assembly_seconds += seconds_since(phase_start);
    phase_start = std::chrono::steady_clock::now();
    check_finite(m_system, faces, std::string(name(axis)) + "-momentum equation at face ");
    m_momentum_solvers[index(axis)].solve(m_system, solution, step_label() + ": " + name(axis) + "-momentum predictor");
    report.linear_iterations += m_momentum_solvers[index(axis)].last_iterations();
    report.momentum_solve_seconds += seconds_since(phase_start);
    phase_start = std::chrono::steady_clock::now();
    for (int row = 0; row < faces.n_rows(); ++row) velocity(faces.index_of_row(row)) = solution[row];
    // The next component's explicit stress reads this one, periodic images and ghosts included.
    fill_velocity_ghosts(m_state.velocity, m_boundaries);
    work.correction[index(axis)] =
        velocity_correction_coefficients(m_state, m_grid, m_settings, axis, faces, work.momentum[index(axis)]);
  }
  report.momentum_assembly_seconds += seconds_since(phase_start);
  return momentum;
}

MassResidual GasSolver::assemble_pressure_step(const TimeDerivative& derivative, double time_step,
                                               const MomentumResidual& momentum, OuterIterationWork& work,
                                               FlowStepReport& report) {
  const auto phase_start = std::chrono::steady_clock::now();
  compute_mass_fluxes(m_state, m_grid, m_boundaries);
  const MassResidual mass = assemble_pressure_correction(m_state, m_grid, m_gas, m_settings, m_numbering,
                                                         work.correction, derivative, time_step, m_system);
  report.mass_residual = normalised_mass_residual(mass, time_step);
  report.momentum_residual = momentum.scale > 0.0 ? momentum.absolute / momentum.scale : momentum.absolute;
  FREEBOARD_CHECK(std::isfinite(report.mass_residual) && std::isfinite(report.momentum_residual), SolverError,
                  step_label() << ": the gas solution became NaN or infinite in outer iteration "
                               << report.outer_iterations << " (mass imbalance " << mass.largest << " kg/s in cell "
                               << index_text(mass.largest_cell) << ")");
  report.pressure_assembly_seconds += seconds_since(phase_start);
  return mass;
}

void GasSolver::correct_pressure(OuterIterationWork& work, FlowStepReport& report) {
  const auto phase_start = std::chrono::steady_clock::now();
  work.solution.setZero(m_numbering.cells.n_rows());
  check_finite(m_system, m_numbering.cells, "pressure correction at cell ");
  m_pressure_solver.solve(m_system, work.solution, step_label() + ": pressure correction",
                          m_settings.freeze_pressure_matrix && report.outer_iterations > 1);
  report.linear_iterations += m_pressure_solver.last_iterations();
  report.pressure_solve_seconds += seconds_since(phase_start);
  apply_pressure_correction(m_state, m_grid, m_boundaries, m_gas, m_settings, m_numbering, work.correction,
                            work.solution);
}

void GasSolver::check_health(FlowStepReport& report, double time_step) const {
  for_each_interior(m_state.pressure.layout, [&](const Index3& cell) {
    const double pressure = m_state.pressure(cell);
    const bool is_physical = std::isfinite(pressure) && (pressure > 0.0 || m_gas.compressibility() == 0.0);
    FREEBOARD_CHECK(is_physical, SolverError,
                    step_label() << ": the pressure in cell " << index_text(cell) << " is " << pressure << " Pa");
  });
  for (Axis axis : all_axes) {
    const UnknownNumbering& faces = m_numbering.faces[index(axis)];
    const FaceField& velocity = m_state.velocity[axis];
    for (int row = 0; row < faces.n_rows(); ++row) {
      const Index3 face = faces.index_of_row(row);
      const double courant = std::fabs(velocity(face)) * time_step / m_grid.spacing_along(axis);
      report.courant_number = std::max(report.courant_number, courant);
      FREEBOARD_CHECK(std::isfinite(courant), SolverError,
                      step_label() << ": the " << name(axis) << "-velocity at face " << index_text(face) << " is "
                                   << velocity(face) << " m/s");
      FREEBOARD_CHECK(courant <= m_settings.cfl_limit, SolverError,
                      step_label() << ": Courant number " << courant << " at the " << name(axis) << "-face "
                                   << index_text(face) << " (u = " << velocity(face) << " m/s, dt = " << time_step
                                   << " s) exceeds cfl_limit = " << m_settings.cfl_limit);
    }
  }
}

CellField hydrostatic_pressure(const StaggeredGrid& grid, const GasProperties& gas, const BoundarySet& boundaries,
                               const Vec3& gravity, double reference_pressure) {
  int vertical = -1;
  for (int d = 0; d < 3; ++d)
    if (gravity[d] != 0.0) {
      FREEBOARD_CHECK(vertical < 0, CaseError, "hydrostatic pressure: gravity must lie along one axis");
      vertical = d;
    }
  CellField pressure(grid, reference_pressure);
  if (vertical < 0) return pressure;
  const Axis axis = all_axes[vertical];
  const double g_dx = gravity[vertical] * grid.spacing_along(axis);
  const double psi = gas.compressibility();
  const int n = grid.cells_along(axis);
  const bool from_top = boundaries.at(axis, Side::high).kind == BoundaryKind::outlet;
  const bool from_bottom = !from_top && boundaries.at(axis, Side::low).kind == BoundaryKind::outlet;
  // p_next - p = (rho + rho_next) / 2 g dx, solved for p_next when going up, for p when going down.
  auto step_up = [&](double p) {
    return psi > 0.0 ? p * (1.0 + 0.5 * psi * g_dx) / (1.0 - 0.5 * psi * g_dx) : p + gas.density * g_dx;
  };
  auto step_down = [&](double p) {
    return psi > 0.0 ? p * (1.0 - 0.5 * psi * g_dx) / (1.0 + 0.5 * psi * g_dx) : p - gas.density * g_dx;
  };
  std::vector<double> column(n);
  if (from_top) {
    double p = reference_pressure;  // in the outlet ghost above cell n-1
    for (int k = n - 1; k >= 0; --k) column[k] = p = step_down(p);
  } else {
    double p = from_bottom ? step_up(reference_pressure) : reference_pressure;
    for (int k = 0; k < n; ++k) {
      column[k] = p;
      p = step_up(p);
    }
  }
  for_each_interior(pressure.layout, [&](const Index3& cell) { pressure(cell) = column[cell[vertical]]; });
  return pressure;
}

}  // namespace freeboard::flow
