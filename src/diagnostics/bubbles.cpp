// Bubbles and the bed surface: see bubbles.hpp.
#include "diagnostics/bubbles.hpp"

#include <cmath>
#include <numbers>

namespace freeboard::diagnostics {

std::vector<Bubble> find_bubbles(const StaggeredGrid& grid, const CellField& void_fraction, double threshold) {
  const long n = grid.n_cells_total();
  std::vector<char> is_visited(std::size_t(n), 0);
  std::vector<Bubble> bubbles;
  const bool is_slab = grid.n_cells[2] == 1;
  std::vector<Index3> stack, members;
  for_each_interior(void_fraction.layout, [&](const Index3& seed) {
    if (!(void_fraction(seed) > threshold) || is_visited[grid.linear_index(seed)]) return;
    // Flood fill of the region of `seed` (an explicit stack: regions can span thousands of cells).
    bool reaches_top = false;
    members.clear();
    stack.assign(1, seed);
    is_visited[grid.linear_index(seed)] = 1;
    while (!stack.empty()) {
      const Index3 cell = stack.back();
      stack.pop_back();
      members.push_back(cell);
      if (cell[1] == grid.n_cells[1] - 1) reaches_top = true;
      for (const Axis axis : all_axes)
        for (const int step : {-1, 1}) {
          const Index3 next = shifted(cell, axis, step);
          const int a = index(axis);
          if (next[a] < 0 || next[a] >= grid.n_cells[a]) continue;
          char& visited = is_visited[grid.linear_index(next)];
          if (visited || !(void_fraction(next) > threshold)) continue;
          visited = 1;
          stack.push_back(next);
        }
    }
    // The region open to the freeboard stays visited (it is not searched again) but is no bubble.
    if (reaches_top) return;
    Bubble bubble;
    bubble.n_cells = int(members.size());
    const double cell_measure = is_slab ? grid.spacing[0] * grid.spacing[1] : grid.cell_volume();
    bubble.area = bubble.n_cells * cell_measure;
    bubble.equivalent_diameter = is_slab ? std::sqrt(4.0 * bubble.area / std::numbers::pi)
                                         : std::cbrt(6.0 * bubble.area / std::numbers::pi);
    bubble.lowest = grid.cell_centre(members.front())[1];
    bubble.highest = bubble.lowest;
    for (const Index3& cell : members) {
      const Vec3 centre = grid.cell_centre(cell);
      for (int a = 0; a < 3; ++a) bubble.centroid[a] += centre[a] / bubble.n_cells;
      bubble.lowest = std::min(bubble.lowest, centre[1]);
      bubble.highest = std::max(bubble.highest, centre[1]);
    }
    bubbles.push_back(bubble);
  });
  return bubbles;
}

std::vector<double> bed_surface_heights(const StaggeredGrid& grid, const CellField& void_fraction, double threshold) {
  std::vector<double> heights(std::size_t(grid.n_cells[0]), grid.origin[1]);
  for (int i = 0; i < grid.n_cells[0]; ++i) {
    auto column_void_fraction = [&](int j) {
      double sum = 0.0;
      for (int k = 0; k < grid.n_cells[2]; ++k) sum += void_fraction({i, j, k});
      return sum / grid.n_cells[2];
    };
    for (int j = grid.n_cells[1] - 1; j > 0; --j) {
      const double upper = column_void_fraction(j), lower = column_void_fraction(j - 1);
      if (lower <= threshold && upper > threshold) {
        const double y_lower = grid.cell_centre({i, j - 1, 0})[1];
        heights[std::size_t(i)] = y_lower + (threshold - lower) / (upper - lower) * grid.spacing[1];
        break;
      }
    }
  }
  return heights;
}

}  // namespace freeboard::diagnostics
