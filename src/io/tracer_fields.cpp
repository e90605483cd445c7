// Tracer fields in a snapshot: see tracer_fields.hpp.
#include "io/tracer_fields.hpp"

#include <vector>

#include "io/hdf5_dataset.hpp"

namespace freeboard::io {

void write_tracer_fields(const File& file, const scalar::TracerTransport& tracers) {
  const Group gas = file.root().open_group("gas");
  write_dataset(gas, "tracer_names", tracers.names(), {.unit = "1", .location = "global"});
  for (int tracer = 0; tracer < tracers.n_tracers(); ++tracer) {
    const CellField& field = tracers.mass_fraction(tracer);
    std::vector<double> values;
    values.reserve(std::size_t(field.layout.interior()[0]) * field.layout.interior()[1] * field.layout.interior()[2]);
    for_each_interior(field.layout, [&](const Index3& cell) { values.push_back(field(cell)); });
    const Index3& n = field.layout.interior();
    const std::vector<std::size_t> shape = {std::size_t(n[2]), std::size_t(n[1]), std::size_t(n[0])};
    write_shaped_dataset(gas, "tracer_" + tracers.names()[tracer], values, shape, {.unit = "1", .location = "cell"});
  }
}

}  // namespace freeboard::io
