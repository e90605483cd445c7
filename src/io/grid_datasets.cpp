// Gas-grid datasets: see grid_datasets.hpp.
#include "io/grid_datasets.hpp"

namespace freeboard::io {

void write_grid_description(const Group& group, const StaggeredGrid& grid) {
  const std::vector<std::int64_t> cells = {grid.n_cells[0], grid.n_cells[1], grid.n_cells[2]};
  const std::vector<double> origin = {grid.origin[0], grid.origin[1], grid.origin[2]};
  const std::vector<double> spacing = {grid.spacing[0], grid.spacing[1], grid.spacing[2]};
  write_dataset(group, "cells", cells, {.unit = "1", .location = "global"});
  write_dataset(group, "origin", origin, {.unit = "m", .location = "global"});
  write_dataset(group, "spacing", spacing, {.unit = "m", .location = "global"});
}

std::vector<std::size_t> interior_shape(const FieldLayout& layout, bool is_vector) {
  const Index3& n = layout.interior();
  std::vector<std::size_t> shape = {std::size_t(n[2]), std::size_t(n[1]), std::size_t(n[0])};
  if (is_vector) shape.push_back(3);
  return shape;
}

}  // namespace freeboard::io
