// Gas checkpoints: see gas_checkpoint.hpp.
#include "io/gas_checkpoint.hpp"

#include <string>

#include "core/error.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"

namespace freeboard::io {

namespace {

// Calls visit(name, values, unit, location) for every stored field of the state, in one fixed order,
// so that writing and reading cannot list different fields.
template <class State, class Visit>
void for_each_field(State& state, Visit&& visit) {
  visit("pressure", state.pressure.values, "Pa", "cell_with_ghosts");
  visit("density", state.density.values, "kg/m^3", "cell_with_ghosts");
  visit("void_fraction", state.void_fraction.values, "1", "cell_with_ghosts");
  visit("void_density", state.void_density.values, "kg/m^3", "cell_with_ghosts");
  visit("previous_void_density", state.previous_void_density.values, "kg/m^3", "cell_with_ghosts");
  visit("before_previous_void_density", state.before_previous_void_density.values, "kg/m^3", "cell_with_ghosts");
  for (const Axis axis : all_axes) {
    const std::string suffix = std::string("_") + name(axis);
    const std::string location = std::string("face_") + name(axis) + "_with_ghosts";
    visit("velocity" + suffix, state.velocity[axis].values, "m/s", location);
    visit("mass_flux" + suffix, state.mass_flux[axis].values, "kg/s", location);
    visit("previous_velocity" + suffix, state.previous_velocity[axis].values, "m/s", location);
    visit("before_previous_velocity" + suffix, state.before_previous_velocity[axis].values, "m/s", location);
  }
}

}  // namespace

void write_gas_checkpoint(const Group& checkpoint, const flow::FlowState& state) {
  const Group gas = checkpoint.create_group("gas");
  write_double_attribute(gas, "time", state.time);
  write_int64_attribute(gas, "n_steps", std::int64_t(state.n_steps));
  for_each_field(state, [&](const std::string& name, const std::vector<double>& values, const char* unit,
                            const std::string& location) {
    write_dataset(gas, name, values, {.unit = unit, .location = location});
  });
}

flow::FlowState read_gas_checkpoint(const Group& checkpoint, const StaggeredGrid& grid) {
  const Group gas = checkpoint.open_group("gas");
  flow::FlowState state(grid, 0.0, 0.0);
  state.time = read_double_attribute(gas, "time");
  state.n_steps = long(read_int64_attribute(gas, "n_steps"));
  for_each_field(state, [&](const std::string& name, std::vector<double>& values, const char*, const std::string&) {
    std::vector<double> stored = read_double_dataset(gas, name);
    FREEBOARD_CHECK(stored.size() == values.size(), IoError,
                    "HDF5 dataset " << gas.describe(name) << " has " << stored.size() << " values, the case's "
                                    << grid.n_cells[0] << " x " << grid.n_cells[1] << " x " << grid.n_cells[2]
                                    << " gas grid needs " << values.size());
    values = std::move(stored);
  });
  return state;
}

}  // namespace freeboard::io
