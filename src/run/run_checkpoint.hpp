// Run checkpoints: the whole state of a Simulation in one HDF5 file, and the way back from it.
//
// The file holds /run (the resolved case text, threads, build: io/provenance.hpp), the particle and
// contact state below /checkpoint (io/dem_checkpoint.hpp, with the gas forcing held over the DEM
// sub-steps), the gas state below /checkpoint/gas when the model has a gas (io/gas_checkpoint.hpp), the
// tracers below /checkpoint/tracers when the case has some (io/tracer_checkpoint.hpp), and the time
// loop's counters. That is everything the next step reads, so a run resumed from it continues
// bit for bit with the same thread count (tests/verification/coupled_restart_test.cpp).
//
// Deliberately not here: when to checkpoint (run/case_run.cpp) and the outputs between checkpoints.
#pragma once

#include <filesystem>

#include "run/simulation.hpp"
#include "io/dem_checkpoint.hpp"
#include "io/provenance.hpp"

namespace freeboard::run {

// Writes the checkpoint file `path` atomically.
void write_run_checkpoint(const std::filesystem::path& path, const Simulation& simulation,
                          const io::TimeLoopState& loop, const io::RunProvenance& provenance);

// What a checkpoint file holds besides the solver state: the case it was run with and its threads.
struct CheckpointOrigin {
  std::string case_text;
  std::int64_t threads = 1;
};

// Throws CaseError when there is no file at `path`.
CheckpointOrigin read_checkpoint_origin(const std::filesystem::path& path);

// The case a resumed run continues: the checkpoint's own, or `given` when it equals the checkpoint's
// in everything but run.end_time (a run can be extended; run/finished_run_averages.hpp keeps the averages
// of the window it finished), output.gas_frame_interval and
// averages.start_time (averages with a new start time begin afresh: the diagnostics of a run can be
// changed without touching its physics), neighbour.skin, [eruptions], the probes and
// output.particle_forces; otherwise a CaseError.
casefile::CaseConfig case_to_resume(const std::filesystem::path& path, const CheckpointOrigin& origin,
                                    const casefile::CaseConfig* given);

// Rebuilds the Simulation of `config` from the checkpoint file `path` and returns it with the time
// loop's state. A compact checkpoint (io/compact_checkpoint.hpp) gives the same state up to its
// rounding, with the particle forcing recomputed from the restored gas. `config` must be the case the checkpoint was written with (up to what case_to_resume
// lets change).
struct ResumedRun {
  std::unique_ptr<Simulation> simulation;
  io::TimeLoopState loop;
  bool is_from_compact_checkpoint = false;
};
ResumedRun resume_from_checkpoint(const std::filesystem::path& path, const casefile::CaseConfig& config);

}  // namespace freeboard::run
