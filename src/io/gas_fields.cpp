// Gas fields in a snapshot: see gas_fields.hpp.
#include "io/gas_fields.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <vector>

#include "core/error.hpp"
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

// The zero-gradient ghosts the gas solver gives the void fraction on non-periodic sides (flow/
// boundary_fill.hpp), which the superficial velocity next to a boundary reads. A snapshot does not say
// which axes are periodic; on a periodic axis the ghosts would hold the image instead.
void copy_interior_into_ghosts(CellField& field) {
  const Index3& n = field.layout.interior();
  for (int k = -1; k <= n[2]; ++k)
    for (int j = -1; j <= n[1]; ++j)
      for (int i = -1; i <= n[0]; ++i) {
        const Index3 inside = {std::clamp(i, 0, n[0] - 1), std::clamp(j, 0, n[1] - 1), std::clamp(k, 0, n[2] - 1)};
        if (inside != Index3{i, j, k}) field({i, j, k}) = field(inside);
      }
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
                       cell_vectors(layout,
                                    [&](const Index3& cell) { return flow::interstitial_velocity_at(state, cell); }),
                       interior_shape(layout, true), {.unit = "m/s", .location = "cell"});
  write_shaped_dataset(gas, "superficial_velocity",
                       cell_vectors(layout,
                                    [&](const Index3& cell) { return flow::superficial_velocity_at(state, cell); }),
                       interior_shape(layout, true), {.unit = "m/s", .location = "cell"});
}

void write_particle_velocity(const File& file, const StaggeredGrid& grid,
                             const std::vector<double>& particle_velocity) {
  FREEBOARD_CHECK(particle_velocity.size() == 3 * std::size_t(grid.n_cells_total()), IoError,
                  "gas fields: a particle velocity of " << particle_velocity.size() << " values for "
                                                        << grid.n_cells_total() << " cells (3 per cell)");
  write_shaped_dataset(file.root().open_group("gas"), "particle_velocity", particle_velocity,
                       interior_shape(FieldLayout(grid.n_cells), true), {.unit = "m/s", .location = "cell"});
}

std::string gas_frame_file_name(std::int64_t output_index) {
  char name[32];
  std::snprintf(name, sizeof(name), "gas_%06lld.h5", static_cast<long long>(output_index));
  return name;
}

SnapshotGas read_gas_fields(const File& file) {
  const Group gas = file.root().open_group("gas");
  const StaggeredGrid grid = read_grid_description(gas);
  SnapshotGas snapshot{grid, flow::FlowState(grid, 0.0, 0.0), {}};
  flow::FlowState& state = snapshot.state;
  state.time = read_double_attribute(gas, "time");
  read_interior_field(gas, "void_fraction", state.void_fraction);
  copy_interior_into_ghosts(state.void_fraction);
  read_interior_field(gas, "pressure", state.pressure);
  read_interior_field(gas, "density", state.density);
  for (const Axis axis : all_axes)
    read_interior_field(gas, "velocity_" + std::string(name(axis)), state.velocity[axis]);
  if (gas.has("particle_velocity"))
    snapshot.particle_velocity =
        read_shaped_dataset(gas, "particle_velocity", interior_shape(FieldLayout(grid.n_cells), true));
  return snapshot;
}

}  // namespace freeboard::io
