// Gas-grid datasets: see grid_datasets.hpp.
#include "io/grid_datasets.hpp"

#include "core/error.hpp"

namespace freeboard::io {

void write_grid_description(const Group& group, const StaggeredGrid& grid) {
  const std::vector<std::int64_t> cells = {grid.n_cells[0], grid.n_cells[1], grid.n_cells[2]};
  const std::vector<double> origin = {grid.origin[0], grid.origin[1], grid.origin[2]};
  const std::vector<double> spacing = {grid.spacing[0], grid.spacing[1], grid.spacing[2]};
  write_dataset(group, "cells", cells, {.unit = "1", .location = "global"});
  write_dataset(group, "origin", origin, {.unit = "m", .location = "global"});
  write_dataset(group, "spacing", spacing, {.unit = "m", .location = "global"});
}

StaggeredGrid read_grid_description(const Group& group) {
  const std::vector<std::int64_t> cells = read_int64_dataset(group, "cells");
  const std::vector<double> origin = read_double_dataset(group, "origin");
  const std::vector<double> spacing = read_double_dataset(group, "spacing");
  FREEBOARD_CHECK(cells.size() == 3 && origin.size() == 3 && spacing.size() == 3, IoError,
                  "the grid description in " << group.describe("cells") << " does not hold three values each");
  StaggeredGrid grid;
  for (int a = 0; a < 3; ++a) {
    FREEBOARD_CHECK(cells[a] >= 1 && spacing[a] > 0.0, IoError,
                    "the grid description in " << group.describe("cells") << " has " << cells[a] << " cells of "
                                               << spacing[a] << " m along axis " << a);
    grid.n_cells[a] = int(cells[a]);
    grid.origin[a] = origin[a];
    grid.spacing[a] = spacing[a];
  }
  return grid;
}

std::vector<std::size_t> interior_shape(const FieldLayout& layout, bool is_vector) {
  const Index3& n = layout.interior();
  std::vector<std::size_t> shape = {std::size_t(n[2]), std::size_t(n[1]), std::size_t(n[0])};
  if (is_vector) shape.push_back(3);
  return shape;
}

}  // namespace freeboard::io
