// Tracer checkpoints: see tracer_checkpoint.hpp.
#include "io/tracer_checkpoint.hpp"

#include "core/error.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"

namespace freeboard::io {

namespace {

Annotation per_cell(const char* unit) { return {.unit = unit, .location = "cell"}; }
Annotation per_tracer(const char* unit) { return {.unit = unit, .location = "global"}; }

}  // namespace

void write_tracer_checkpoint(const Group& checkpoint, const std::vector<std::string>& names,
                             const scalar::TracerCheckpoint& state) {
  const Group group = checkpoint.create_group("tracers");
  write_double_attribute(group, "time", state.time);
  write_int64_attribute(group, "n_steps", std::int64_t(state.n_steps));
  write_dataset(group, "names", names, per_tracer("1"));
  write_dataset(group, "carrier_density", state.carrier_density, per_cell("kg/m^3"));
  for (std::size_t k = 0; k < names.size(); ++k)
    write_dataset(group, "mass_fraction_" + names[k], state.mass_fraction.at(k), per_cell("1"));
  write_dataset(group, "injected", state.injected, per_tracer("kg"));
  write_dataset(group, "outflow", state.outflow, per_tracer("kg"));
}

scalar::TracerCheckpoint read_tracer_checkpoint(const Group& checkpoint, const std::vector<std::string>& names) {
  FREEBOARD_CHECK(checkpoint.has("tracers"), IoError,
                  "HDF5 " << checkpoint.describe("tracers") << " does not exist, but the case has tracers");
  const Group group = checkpoint.open_group("tracers");
  const std::vector<std::string> stored = read_string_array_dataset(group, "names");
  FREEBOARD_CHECK(stored == names, IoError, "HDF5 " << group.describe("names") << " lists other tracers than the case");
  scalar::TracerCheckpoint state;
  state.time = read_double_attribute(group, "time");
  state.n_steps = long(read_int64_attribute(group, "n_steps"));
  state.carrier_density = read_double_dataset(group, "carrier_density");
  for (const std::string& name : names)
    state.mass_fraction.push_back(read_double_dataset(group, "mass_fraction_" + name));
  state.injected = read_double_dataset(group, "injected");
  state.outflow = read_double_dataset(group, "outflow");
  return state;
}

}  // namespace freeboard::io
