// DEM checkpoints: the complete particle and contact state, stored so that a restart continues bit
// for bit.
//
// Everything the next step reads is stored exactly: every Particles array (mass, force and torque
// included) and the Adams-Bashforth histories with n_history_levels, in SLOT order rather than id
// order, because the summation order of the pair loop follows the memory order and a restart must
// reproduce it; the contact records with their tangential springs (dem/contact_record.hpp); the
// time, the step, the steps since the last re-sort and any named integer counters of the time loop.
// Doubles are stored as native doubles, so they round-trip bit for bit (-0.0, denormals, infinities).
// The gas forcing held over the DEM sub-steps (dem::LinearForcing) is stored with the particles.
// Everything lives below /checkpoint (layout in src/io/README.md), beside /checkpoint/gas.
//
// A compact DEM checkpoint (io/compact_checkpoint.hpp) keeps of the particles only what a run cannot
// do without: id, species, radius and mass (compressed) and the position, velocity and angular velocity
// rounded to single precision (their relative change at most 6e-8; at the reference bed's 0.5 m a
// position moves by at most 0.03 um, 1 % of its deepest contact overlap of 3 um), and the contact
// records with their tangential springs in single precision: a settled bed's springs carry its
// friction, and resetting them set it moving (the kinetic energy of the bed at rest changed by 93 %
// in 10 gas steps against 0.01 % for the rounding, bench/compact-resume.sh). No forces, histories,
// gas forcing or neighbour reference: the run resumed from it recomputes the forces, starts the
// Adams-Bashforth history afresh (as at t = 0; 5e-6 of kinetic energy in the same test), and builds
// its neighbour list around the stored positions (the reader returns them as the reference). /checkpoint
// then carries the attribute `compact` = 1.
//
// Deliberately not here: the gas state (io/gas_checkpoint.hpp), the decision when to checkpoint, and
// the check that a restart uses the same case (src/app compares /run/case_text).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "dem/contact_record.hpp"
#include "dem/particles.hpp"
#include "io/hdf5_file.hpp"
#include "io/provenance.hpp"

namespace freeboard::io {

// The time loop's own state at the moment of the checkpoint.
struct TimeLoopState {
  double time = 0.0;  // [s]
  std::int64_t step = 0;
  std::int64_t n_steps_since_sort = 0;
  std::map<std::string, std::int64_t> counters;  // free-form named counters (outputs written, ...)
};

struct DemCheckpoint {
  dem::Particles particles;  // in the slot order of the checkpointed run
  std::vector<dem::ContactRecord> contacts;
  TimeLoopState loop;
  // The neighbour list's reference positions (x, y, z per slot, float): restoring them makes the
  // restarted run rebuild its list at the same steps as the uninterrupted one (dem/neighbour_list.hpp).
  std::vector<float> neighbour_reference_position;
  bool is_compact = false;  // read from a compact checkpoint: forces and histories are empty
};

// Writes group /checkpoint (particles, contacts, loop state) into an open file.
void write_dem_checkpoint(const File& file, const dem::Particles& particles,
                          std::span<const dem::ContactRecord> contacts, const TimeLoopState& loop,
                          std::span<const float> neighbour_reference_position = {});

// Writes group /checkpoint of a compact checkpoint (particles, contacts and loop state) into an open file.
void write_compact_dem_checkpoint(const File& file, const dem::Particles& particles,
                                  std::span<const dem::ContactRecord> contacts, const TimeLoopState& loop);

// Reads group /checkpoint of an open file, compact or not (force and torque of a compact one are zero,
// its springs widened from floats);
// throws IoError on missing or inconsistent data.
DemCheckpoint read_dem_checkpoint(const File& file);

// Writes the checkpoint file `path` atomically: /run plus /checkpoint.
void write_dem_checkpoint_file(const std::filesystem::path& path, const dem::Particles& particles,
                               std::span<const dem::ContactRecord> contacts, const TimeLoopState& loop,
                               const RunProvenance& provenance,
                               std::span<const float> neighbour_reference_position = {});

DemCheckpoint read_dem_checkpoint_file(const std::filesystem::path& path);

}  // namespace freeboard::io
