// Bubbles and the bed surface: see bubbles.hpp.
#include "diagnostics/bubbles.hpp"

#include <cmath>
#include <numbers>

namespace freeboard::diagnostics {

Bubble bubble_of(const StaggeredGrid& grid, const CellRegion& region) {
  const bool is_slab = grid.n_cells[2] == 1;
  Bubble bubble;
  bubble.n_cells = int(region.cells.size());
  const double cell_measure = is_slab ? grid.spacing[0] * grid.spacing[1] : grid.cell_volume();
  bubble.area = bubble.n_cells * cell_measure;
  bubble.equivalent_diameter =
      is_slab ? std::sqrt(4.0 * bubble.area / std::numbers::pi) : std::cbrt(6.0 * bubble.area / std::numbers::pi);
  bubble.lowest = grid.cell_centre(region.cells.front())[1];
  bubble.highest = bubble.lowest;
  for (const Index3& cell : region.cells) {
    const Vec3 centre = grid.cell_centre(cell);
    for (int a = 0; a < 3; ++a) bubble.centroid[a] += centre[a] / bubble.n_cells;
    bubble.lowest = std::min(bubble.lowest, centre[1]);
    bubble.highest = std::max(bubble.highest, centre[1]);
  }
  return bubble;
}

std::vector<Bubble> find_bubbles(const StaggeredGrid& grid, const CellField& void_fraction, double threshold) {
  std::vector<Bubble> bubbles;
  // The region open to the freeboard is the freeboard itself, no bubble.
  for (const CellRegion& region : connected_regions(grid, void_fraction, threshold))
    if (!region.reaches_top) bubbles.push_back(bubble_of(grid, region));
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
