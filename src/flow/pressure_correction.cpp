#include "flow/pressure_correction.hpp"

#include <cmath>

#include "flow/boundary_fill.hpp"

namespace freeboard::flow {

std::vector<double> velocity_correction_coefficients(const FlowState& state, const StaggeredGrid& grid,
                                                     const FlowSettings& settings, Axis axis,
                                                     const UnknownNumbering& numbering,
                                                     const MomentumCoefficients& coefficients) {
  std::vector<double> d(numbering.n_rows(), 0.0);
  for (int row = 0; row < numbering.n_rows(); ++row) {
    const Index3 face = numbering.index_of_row(row);
    const double face_void_fraction = state.face_void_fraction[axis](face);
    double diagonal = coefficients.relaxed_diagonal[row];
    if (settings.coupling == PressureCoupling::simplec) diagonal -= coefficients.neighbour_sum[row];
    d[row] = face_void_fraction * grid.face_area(axis) / diagonal;
  }
  return d;
}

namespace {

// Adds the imbalance of `cell` [kg/s] to the sums of `residual`.
void add_to_residual(MassResidual& residual, const Index3& cell, double imbalance) {
  const double size = std::fabs(imbalance);
  residual.absolute += size;
  if (size > residual.largest || std::isnan(size)) {
    residual.largest = size;
    residual.largest_cell = cell;
  }
}

}  // namespace

MassResidual mass_residual(const FlowState& state, const StaggeredGrid& grid, const TimeDerivative& derivative,
                           double time_step) {
  MassResidual residual;
  for_each_interior(state.pressure.layout, [&](const Index3& cell) {
    add_to_residual(residual, cell, cell_mass_imbalance(state, grid, derivative, time_step, cell));
  });
  return residual;
}

MassResidual assemble_pressure_correction(const FlowState& state, const StaggeredGrid& grid, const GasProperties& gas,
                                          const FlowSettings& settings, const FlowNumbering& numbering,
                                          const std::array<std::vector<double>, 3>& correction_coefficients,
                                          const TimeDerivative& derivative, double time_step, LinearSystem& system) {
  const UnknownNumbering& cells = numbering.cells;
  system.reset(cells.n_rows());
  const double compressibility_diagonal =
      settings.pressure_relaxation * derivative.current * gas.compressibility() * grid.cell_volume() / time_step;
  MassResidual residual;
  for (int row = 0; row < cells.n_rows(); ++row) {
    const Index3 cell = cells.index_of_row(row);
    const double imbalance = cell_mass_imbalance(state, grid, derivative, time_step, cell);
    add_to_residual(residual, cell, imbalance);
    if (row == numbering.pinned_cell_row) {
      system.entries.emplace_back(row, row, 1.0);
      continue;
    }
    double diagonal = compressibility_diagonal * state.void_fraction(cell);
    for (Axis axis : all_axes)
      for (int direction : {-1, 1}) {
        const Index3 face = direction > 0 ? shifted(cell, axis, 1) : cell;
        const int face_row = numbering.faces[index(axis)].row_of(face);
        if (face_row < 0) continue;  // a wall or inflow face: its flux is fixed
        const double link = face_void_density(state.void_density, axis, face) *
                            correction_coefficients[index(axis)][face_row] * grid.face_area(axis);
        diagonal += link;
        const int neighbour_row = cells.row_of(shifted(cell, axis, direction));
        // An outlet ghost holds p' = 0 and a pinned cell too: their links only add to the diagonal.
        if (neighbour_row >= 0 && neighbour_row != numbering.pinned_cell_row)
          system.entries.emplace_back(row, neighbour_row, -link);
      }
    system.entries.emplace_back(row, row, diagonal);
    system.right_hand_side[row] = -imbalance;
  }
  return residual;
}

void update_density(FlowState& state, const GasProperties& gas) {
  for (std::size_t i = 0; i < state.pressure.values.size(); ++i) {
    state.density.values[i] = gas.density_at(state.pressure.values[i]);
    state.void_density.values[i] = state.void_fraction.values[i] * state.density.values[i];
  }
}

void apply_pressure_correction(FlowState& state, const StaggeredGrid& grid, const BoundarySet& boundaries,
                               const GasProperties& gas, const FlowSettings& settings, const FlowNumbering& numbering,
                               const std::array<std::vector<double>, 3>& correction_coefficients,
                               const Eigen::VectorXd& pressure_correction) {
  CellField correction(grid, 0.0);
  for (int row = 0; row < numbering.cells.n_rows(); ++row)
    correction(numbering.cells.index_of_row(row)) = pressure_correction[row];
  fill_cell_ghosts(correction, boundaries, OutletGhost::zero);

  for (Axis axis : all_axes) {
    const UnknownNumbering& faces = numbering.faces[index(axis)];
    FaceField& velocity = state.velocity[axis];
    for (int row = 0; row < faces.n_rows(); ++row) {
      const Index3 face = faces.index_of_row(row);
      velocity(face) +=
          correction_coefficients[index(axis)][row] * (correction(shifted(face, axis, -1)) - correction(face));
    }
  }
  fill_velocity_ghosts(state.velocity, boundaries);

  for_each_interior(state.pressure.layout, [&](const Index3& cell) {
    state.pressure(cell) += settings.pressure_relaxation * correction(cell);
  });
  fill_cell_ghosts(state.pressure, boundaries, OutletGhost::outlet_pressure);
  update_density(state, gas);
}

}  // namespace freeboard::flow
