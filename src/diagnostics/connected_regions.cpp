// Connected regions of a cell field above a threshold: see connected_regions.hpp.
#include "diagnostics/connected_regions.hpp"

namespace freeboard::diagnostics {

std::vector<CellRegion> connected_regions(const StaggeredGrid& grid, const CellField& field, double threshold) {
  std::vector<char> is_visited(std::size_t(grid.n_cells_total()), 0);
  std::vector<CellRegion> regions;
  std::vector<Index3> stack;
  for_each_interior(field.layout, [&](const Index3& seed) {
    if (!(field(seed) > threshold) || is_visited[grid.linear_index(seed)]) return;
    // An explicit stack: regions (the freeboard) can span thousands of cells.
    CellRegion region;
    stack.assign(1, seed);
    is_visited[grid.linear_index(seed)] = 1;
    while (!stack.empty()) {
      const Index3 cell = stack.back();
      stack.pop_back();
      region.cells.push_back(cell);
      if (cell[1] == grid.n_cells[1] - 1) region.reaches_top = true;
      for (const Axis axis : all_axes)
        for (const int step : {-1, 1}) {
          const Index3 next = shifted(cell, axis, step);
          const int a = index(axis);
          if (next[a] < 0 || next[a] >= grid.n_cells[a]) continue;
          char& visited = is_visited[grid.linear_index(next)];
          if (visited || !(field(next) > threshold)) continue;
          visited = 1;
          stack.push_back(next);
        }
    }
    regions.push_back(std::move(region));
  });
  return regions;
}

std::vector<int> region_labels(const StaggeredGrid& grid, const std::vector<CellRegion>& regions) {
  std::vector<int> labels(std::size_t(grid.n_cells_total()), -1);
  for (std::size_t r = 0; r < regions.size(); ++r)
    for (const Index3& cell : regions[r].cells) labels[std::size_t(grid.linear_index(cell))] = int(r);
  return labels;
}

}  // namespace freeboard::diagnostics
