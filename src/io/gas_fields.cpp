// Gas fields in a snapshot: see gas_fields.hpp.
#include "io/gas_fields.hpp"

#include <array>
#include <vector>

#include "flow/cell_centred_velocity.hpp"
#include "io/grid_datasets.hpp"
#include "io/hdf5_attribute.hpp"

namespace freeboard::io {

namespace {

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
  write_grid_description(gas, grid);

  const FieldLayout& layout = state.pressure.layout;
  write_interior_field(gas, "void_fraction", state.void_fraction, {.unit = "1", .location = "cell"});
  write_interior_field(gas, "pressure", state.pressure, {.unit = "Pa", .location = "cell"});
  write_interior_field(gas, "density", state.density, {.unit = "kg/m^3", .location = "cell"});
  for (const Axis axis : all_axes) {
    const FaceField& velocity = state.velocity[axis];
    const std::string suffix = name(axis);
    write_interior_field(gas, "velocity_" + suffix, velocity, {.unit = "m/s", .location = "face_" + suffix});
  }
  write_shaped_dataset(gas, "interstitial_velocity",
                       cell_vectors(layout, [&](const Index3& cell) { return flow::interstitial_velocity_at(state, cell); }),
                       interior_shape(layout, true), {.unit = "m/s", .location = "cell"});
  write_shaped_dataset(gas, "superficial_velocity",
                       cell_vectors(layout, [&](const Index3& cell) { return flow::superficial_velocity_at(state, cell); }),
                       interior_shape(layout, true), {.unit = "m/s", .location = "cell"});
}

}  // namespace freeboard::io
