// Gas fields in a snapshot: see gas_fields.hpp.
#include "io/gas_fields.hpp"

#include <array>
#include <vector>

#include "flow/cell_centred_velocity.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"

namespace freeboard::io {

namespace {

// Interior values of a stored field, x fastest.
template <class Field>
std::vector<double> interior_values(const Field& field) {
  std::vector<double> values;
  values.reserve(std::size_t(field.layout.interior()[0]) * field.layout.interior()[1] * field.layout.interior()[2]);
  for_each_interior(field.layout, [&](const Index3& at) { values.push_back(field(at)); });
  return values;
}

// The HDF5 shape nz x ny x nx of a layout (plus a trailing 3 for a vector).
std::vector<std::size_t> shape_of(const FieldLayout& layout, bool is_vector = false) {
  const Index3& n = layout.interior();
  std::vector<std::size_t> shape = {std::size_t(n[2]), std::size_t(n[1]), std::size_t(n[0])};
  if (is_vector) shape.push_back(3);
  return shape;
}

// A cell-centred vector at every interior cell: values (nz, ny, nx, 3).
template <class CellVector>
std::vector<double> cell_vectors(const FieldLayout& cells, CellVector&& at) {
  std::vector<double> values;
  for_each_interior(cells, [&](const Index3& cell) {
    const Vec3 vector = at(cell);
    values.insert(values.end(), {vector[0], vector[1], vector[2]});
  });
  return values;
}

}  // namespace

void write_gas_fields(const File& file, const StaggeredGrid& grid, const flow::FlowState& state) {
  const Group gas = file.root().create_group("gas");
  write_double_attribute(gas, "time", state.time);
  const std::vector<std::int64_t> cells = {grid.n_cells[0], grid.n_cells[1], grid.n_cells[2]};
  write_dataset(gas, "cells", cells, {.unit = "1", .location = "global"});
  const std::vector<double> origin = {grid.origin[0], grid.origin[1], grid.origin[2]};
  const std::vector<double> spacing = {grid.spacing[0], grid.spacing[1], grid.spacing[2]};
  write_dataset(gas, "origin", origin, {.unit = "m", .location = "global"});
  write_dataset(gas, "spacing", spacing, {.unit = "m", .location = "global"});

  const FieldLayout& layout = state.pressure.layout;
  write_shaped_dataset(gas, "void_fraction", interior_values(state.void_fraction), shape_of(layout), {.unit = "1", .location = "cell"});
  write_shaped_dataset(gas, "pressure", interior_values(state.pressure), shape_of(layout), {.unit = "Pa", .location = "cell"});
  write_shaped_dataset(gas, "density", interior_values(state.density), shape_of(layout), {.unit = "kg/m^3", .location = "cell"});
  for (const Axis axis : all_axes) {
    const FaceField& velocity = state.velocity[axis];
    const std::string suffix = name(axis);
    write_shaped_dataset(gas, "velocity_" + suffix, interior_values(velocity), shape_of(velocity.layout),
                         {.unit = "m/s", .location = "face_" + suffix});
  }
  write_shaped_dataset(gas, "interstitial_velocity",
                       cell_vectors(layout, [&](const Index3& cell) { return flow::interstitial_velocity_at(state, cell); }),
                       shape_of(layout, true), {.unit = "m/s", .location = "cell"});
  write_shaped_dataset(gas, "superficial_velocity",
                       cell_vectors(layout, [&](const Index3& cell) { return flow::superficial_velocity_at(state, cell); }),
                       shape_of(layout, true), {.unit = "m/s", .location = "cell"});
}

}  // namespace freeboard::io
