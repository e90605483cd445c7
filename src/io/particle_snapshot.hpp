// Particle snapshots: one HDF5 file per output time with the particle state needed for analysis.
//
// A snapshot holds /run (io/provenance.hpp) and /particles with one dataset per property, written in
// id order whatever the current slot order, so that snapshots of one run, of a restarted run or of
// a run with another re-sort interval compare row by row. Datasets: id, species, radius [m], mass [kg]
// (so that a bed of several densities starts again with each particle's own), frozen (1 for a particle
// held fixed, else 0), position [m], velocity [m/s], angular_velocity [rad/s], all with location
// "particle", plus
// polyvertex_connectivity (row numbers 0..count-1, the vertex list XDMF readers need to draw the
// particles as points). /particles carries the attributes time [s], step and count. The files are
// written atomically (io/atomic_file.hpp); the layout is documented in src/io/README.md.
//
// With output.particle_forces the run adds the parts of each particle's force (write_particle_forces).
// Deliberately not here: total forces, torques and integrator histories (they are derived or
// transient; the checkpoint, io/dem_checkpoint.hpp, stores them for restarts), and the gas fields,
// which a coupled run adds to the same file through `also_write` (io/gas_fields.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "dem/particles.hpp"
#include "io/provenance.hpp"

namespace freeboard::io {

struct ParticleSnapshot {
  // In id order. force and torque are zero-filled to the particle count and the multistep history is
  // empty (n_history_levels = 0). mass is zero-filled when the file has none (an older snapshot): the
  // caller then computes it from the case's density; `has_mass` says which.
  dem::Particles particles;
  bool has_mass = false;
  double time = 0.0;  // [s]
  std::int64_t step = 0;
};

// Writes the snapshot file `path` atomically. `time` [s] and `step` are those of the particle state;
// `also_write`, when given, adds further groups to the open file before it is closed and renamed.
void write_particle_snapshot(const std::filesystem::path& path, const dem::Particles& particles, double time,
                             std::int64_t step, const RunProvenance& provenance,
                             const std::function<void(const File&)>& also_write = {});

// Adds to /particles of an open snapshot the parts of each particle's force (dem::ForceParts, per slot
// of `particles`), in id order like the other datasets, unit N, location "particle": contact_force,
// wall_force (the walls' share of contact_force), drag_force and pressure_gradient_force. Nothing is
// written while `parts` is empty (a snapshot before the first step).
void write_particle_forces(const File& file, const dem::Particles& particles, const dem::ForceParts& parts);

// The names of the datasets write_particle_forces adds, in the order it writes them.
inline constexpr const char* particle_force_datasets[] = {"contact_force", "wall_force", "drag_force",
                                                          "pressure_gradient_force"};

// Reads a snapshot written by write_particle_snapshot; throws IoError on a missing or malformed file.
ParticleSnapshot read_particle_snapshot(const std::filesystem::path& path);

// The file name of the snapshot with the given output number: particle_snapshot_file_name(42) ==
// "particles_000042.h5".
std::string particle_snapshot_file_name(std::int64_t output_index);

}  // namespace freeboard::io
