// The dome shell's particle velocity: see dome_shell.hpp.
#include "diagnostics/dome_shell.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "core/error.hpp"

namespace freeboard::diagnostics {

SolidsColumns solids_columns(const StaggeredGrid& grid, const CellField& void_fraction,
                             const std::vector<double>& particle_velocity, double solids_threshold) {
  FREEBOARD_CHECK(particle_velocity.size() == 3 * std::size_t(grid.n_cells_total()), CaseError,
                  "eruptions: a particle velocity field of " << particle_velocity.size() << " values for "
                                                             << grid.n_cells_total() << " cells (3 per cell)");
  SolidsColumns columns;
  columns.n_columns = grid.n_cells[0];
  columns.n_rows = grid.n_cells[1];
  const std::size_t n = std::size_t(columns.n_columns) * std::size_t(columns.n_rows);
  columns.solids.assign(n, 0.0);
  columns.vertical_momentum.assign(n, 0.0);
  const int nz = grid.n_cells[2];
  for (int j = 0; j < grid.n_cells[1]; ++j)
    for (int i = 0; i < grid.n_cells[0]; ++i) {
      double mean_solids = 0.0, solids = 0.0, momentum = 0.0;
      for (int k = 0; k < nz; ++k) {
        const Index3 cell{i, j, k};
        const double fraction = 1.0 - void_fraction(cell);
        mean_solids += fraction / nz;
        const double vertical = particle_velocity[std::size_t(3 * grid.linear_index(cell) + 1)];
        if (std::isfinite(vertical)) {
          solids += fraction;
          momentum += fraction * vertical;
        }
      }
      if (!(mean_solids > solids_threshold)) continue;
      const std::size_t entry = std::size_t(i) + std::size_t(columns.n_columns) * std::size_t(j);
      columns.solids[entry] = solids;
      columns.vertical_momentum[entry] = momentum;
    }
  return columns;
}

DomeShell dome_shell(const StaggeredGrid& grid, const Dome& dome, double central_band) {
  DomeShell shell;
  for (int i = dome.first_column; i <= dome.last_column; ++i) {
    const double offset = std::abs(grid.cell_centre({i, 0, 0})[0] - dome.apex_x);
    if (i == dome.apex_column || offset <= central_band * dome.half_width) {
      shell.columns.push_back(i);
      shell.roof_heights.push_back(dome.roof_heights[std::size_t(i - dome.first_column)]);
    }
  }
  return shell;
}

double shell_vertical_velocity(const StaggeredGrid& grid, const SolidsColumns& solids, const DomeShell& shell) {
  double total = 0.0, momentum = 0.0;
  for (std::size_t c = 0; c < shell.columns.size(); ++c) {
    const int i = shell.columns[c];
    for (int j = 0; j < solids.n_rows; ++j) {
      if (!(grid.cell_centre({i, j, 0})[1] > shell.roof_heights[c])) continue;
      const std::size_t entry = std::size_t(i) + std::size_t(solids.n_columns) * std::size_t(j);
      total += solids.solids[entry];
      momentum += solids.vertical_momentum[entry];
    }
  }
  return total > 0.0 ? momentum / total : std::numeric_limits<double>::quiet_NaN();
}

namespace {

// The entry of column i's surface cell: the highest cell with solids (and a particle velocity) at or
// below y_s + dy/2, the cell the surface lies in; none when the column has no such cell.
std::optional<std::size_t> surface_cell(const StaggeredGrid& grid, const SolidsColumns& solids, int i,
                                        double surface_height) {
  const double top = surface_height + 0.5 * grid.spacing[1];
  for (int j = solids.n_rows - 1; j >= 0; --j) {
    const std::size_t entry = std::size_t(i) + std::size_t(solids.n_columns) * std::size_t(j);
    if (grid.cell_centre({i, j, 0})[1] <= top && solids.solids[entry] > 0.0) return entry;
  }
  return std::nullopt;
}

}  // namespace

std::vector<double> surface_solids_velocities(const StaggeredGrid& grid, const SolidsColumns& solids,
                                              const std::vector<double>& surface_heights) {
  std::vector<double> velocities(std::size_t(solids.n_columns), std::numeric_limits<double>::quiet_NaN());
  for (int i = 0; i < solids.n_columns; ++i)
    if (const auto entry = surface_cell(grid, solids, i, surface_heights[std::size_t(i)]))
      velocities[std::size_t(i)] = solids.vertical_momentum[*entry] / solids.solids[*entry];
  return velocities;
}

double shell_surface_velocity(const StaggeredGrid& grid, const SolidsColumns& solids, const DomeShell& shell,
                              const std::vector<double>& surface_heights) {
  double total = 0.0, momentum = 0.0;
  for (const int i : shell.columns)
    if (const auto entry = surface_cell(grid, solids, i, surface_heights[std::size_t(i)])) {
      total += solids.solids[*entry];
      momentum += solids.vertical_momentum[*entry];
    }
  return total > 0.0 ? momentum / total : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace freeboard::diagnostics
