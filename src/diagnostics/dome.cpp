// Dome: see dome.hpp.
#include "diagnostics/dome.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace freeboard::diagnostics {

Dome measure_dome(const StaggeredGrid& grid, const CellField& void_fraction, double void_threshold,
                  const std::vector<Index3>& cells, const std::vector<double>& surface_heights) {
  Dome dome;
  dome.first_column = grid.n_cells[0];
  dome.last_column = -1;
  for (const Index3& cell : cells) {
    dome.first_column = std::min(dome.first_column, cell[0]);
    dome.last_column = std::max(dome.last_column, cell[0]);
  }
  const int n_columns = dome.last_column - dome.first_column + 1;
  const double dy = grid.spacing[1];

  // The roof: from the highest bubble cell of each column (any z) to the threshold crossing above it.
  std::vector<Index3> highest(std::size_t(n_columns), Index3{0, -1, 0});
  for (const Index3& cell : cells) {
    Index3& top = highest[std::size_t(cell[0] - dome.first_column)];
    if (cell[1] > top[1]) top = cell;
  }
  dome.roof_heights.resize(std::size_t(n_columns));
  dome.thickness.resize(std::size_t(n_columns));
  for (int c = 0; c < n_columns; ++c) {
    const Index3& top = highest[std::size_t(c)];
    const double inside = void_fraction(top), above = void_fraction(shifted(top, Axis::y, 1));
    const double roof = grid.cell_centre(top)[1] + (inside - void_threshold) / (inside - above) * dy;
    dome.roof_heights[std::size_t(c)] = roof;
    dome.thickness[std::size_t(c)] = surface_heights[std::size_t(dome.first_column + c)] - roof;
  }
  dome.minimum_thickness = *std::min_element(dome.thickness.begin(), dome.thickness.end());

  // The apex: the highest surface over the dome, a flat top by its middle.
  double highest_surface = surface_heights[std::size_t(dome.first_column)];
  for (int i = dome.first_column; i <= dome.last_column; ++i)
    highest_surface = std::max(highest_surface, surface_heights[std::size_t(i)]);
  double x_sum = 0.0;
  int n_top = 0;
  for (int i = dome.first_column; i <= dome.last_column; ++i)
    if (surface_heights[std::size_t(i)] >= highest_surface - 1e-9 * dy) {
      x_sum += grid.cell_centre({i, 0, 0})[0];
      ++n_top;
    }
  dome.apex_x = x_sum / n_top;
  dome.apex_height = highest_surface;
  dome.apex_column =
      std::clamp(int(std::floor((dome.apex_x - grid.origin[0]) / grid.spacing[0])), 0, grid.n_cells[0] - 1);

  // The half-width: the widest row (j, k) of bubble cells, end to end.
  std::map<std::pair<int, int>, std::pair<int, int>> rows;  // (j, k) -> lowest and highest i
  for (const Index3& cell : cells) {
    const auto [entry, is_new] = rows.try_emplace({cell[1], cell[2]}, cell[0], cell[0]);
    if (!is_new) {
      entry->second.first = std::min(entry->second.first, cell[0]);
      entry->second.second = std::max(entry->second.second, cell[0]);
    }
  }
  int widest = 0;
  for (const auto& [row, extent] : rows) widest = std::max(widest, extent.second - extent.first + 1);
  dome.half_width = 0.5 * widest * grid.spacing[0];
  return dome;
}

}  // namespace freeboard::diagnostics
