// Compact checkpoints: see compact_checkpoint.hpp.
#include "io/compact_checkpoint.hpp"

#include "io/atomic_file.hpp"
#include "io/dem_checkpoint.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/hdf5_file.hpp"

namespace freeboard::io {

void write_compact_checkpoint(const std::filesystem::path& checkpoint, const std::filesystem::path& compact) {
  const File source = File::open_read_only(checkpoint);
  DemCheckpoint saved = read_dem_checkpoint(source);
  saved.loop.counters["forces_are_current"] = 0;
  if (const auto frames = saved.loop.counters.find("gas_frames"); frames != saved.loop.counters.end())
    saved.loop.counters["first_gas_frame"] = frames->second;
  const Group source_checkpoint = source.root().open_group("checkpoint");
  write_hdf5_atomically(compact, [&](const File& file) {
    copy_object(source.root(), "run", file.root());
    write_compact_dem_checkpoint(file, saved.particles, saved.contacts, saved.loop);
    const Group compact_checkpoint = file.root().open_group("checkpoint");
    // The solver states beside the particles' (run/run_checkpoint.cpp), each present or not: exact,
    // compressed (the 2D bed's z velocities and the tracer's empty cells are zeros).
    for (const char* state : {"gas", "bubbles", "averages", "tracers"})
      if (source_checkpoint.has(state)) copy_compressed(source_checkpoint, state, compact_checkpoint);
  });
}

}  // namespace freeboard::io
