// Gas-grid datasets: the grid description and interior fields as shaped HDF5 datasets.
//
// Every file that holds fields on the gas grid (/gas of a snapshot, /averages of averages.h5) describes
// the grid the same way: `cells` (nx, ny, nz; int64), `origin` and `spacing` (x, y, z; m), location
// "global"; and stores a field's interior values as an nz x ny x nx dataset (x fastest, the order of
// for_each_interior), one longer along a face field's own axis, with a trailing 3 for vectors. The
// readers (the XDMF index, analysis/freeboard_h5.py) rely on this one layout.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/grid_field.hpp"
#include "io/hdf5_dataset.hpp"

namespace freeboard::io {

// Writes `cells`, `origin` and `spacing` of `grid` below `group`.
void write_grid_description(const Group& group, const StaggeredGrid& grid);
// Reads them back; throws IoError when a dataset is missing or has the wrong length.
StaggeredGrid read_grid_description(const Group& group);

// The HDF5 shape nz x ny x nx of a layout's interior, with a trailing 3 for a vector.
std::vector<std::size_t> interior_shape(const FieldLayout& layout, bool is_vector = false);

// Writes the interior values of a cell or face field as a shaped dataset.
template <class Field>
void write_interior_field(const Group& group, const std::string& name, const Field& field,
                          const Annotation& annotation) {
  std::vector<double> values;
  values.reserve(std::size_t(field.layout.interior()[0]) * field.layout.interior()[1] * field.layout.interior()[2]);
  for_each_interior(field.layout, [&](const Index3& at) { values.push_back(field(at)); });
  write_shaped_dataset(group, name, values, interior_shape(field.layout), annotation);
}

// Reads the interior values of a cell or face field written by write_interior_field into `field`
// (ghosts untouched); throws IoError when the dataset's shape does not fit the field.
template <class Field>
void read_interior_field(const Group& group, const std::string& name, Field& field) {
  const std::vector<double> values = read_shaped_dataset(group, name, interior_shape(field.layout));
  std::size_t next = 0;
  for_each_interior(field.layout, [&](const Index3& at) { field(at) = values[next++]; });
}

}  // namespace freeboard::io
