// Tracer fields in a snapshot: see tracer_fields.hpp.
#include "io/tracer_fields.hpp"

#include "io/grid_datasets.hpp"

namespace freeboard::io {

void write_tracer_fields(const File& file, const scalar::TracerTransport& tracers) {
  const Group gas = file.root().open_group("gas");
  write_dataset(gas, "tracer_names", tracers.names(), {.unit = "1", .location = "global"});
  for (int tracer = 0; tracer < tracers.n_tracers(); ++tracer)
    write_interior_field(gas, "tracer_" + tracers.names()[tracer], tracers.mass_fraction(tracer),
                         {.unit = "1", .location = "cell"});
}

}  // namespace freeboard::io
