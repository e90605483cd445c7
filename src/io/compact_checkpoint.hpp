// Compact checkpoints: a run's checkpoint cut down to a file small enough to keep with the code, so
// that a long run survives the loss of the machine it ran on (the reference bed: about 100 MB of
// checkpoint, of which the contact list, the Adams-Bashforth histories and the gas forcing take two
// thirds and the particle kinematics in double precision most of the rest).
//
// The compact file holds /run unchanged, /checkpoint with the time loop's state and the particles of
// write_compact_dem_checkpoint (io/dem_checkpoint.hpp: kinematics in single precision, no forces,
// histories or contacts), and the gas, bubble-track, time-average and tracer groups copied unchanged,
// in double precision. Its counters differ from the source's in two: `forces_are_current` = 0 (the
// forces were not kept) and `first_gas_frame` = the number of gas frames written so far, because the
// frames stay behind on the old machine: the eruption analysis of the resumed run starts afresh there
// (app/case_run.cpp).
//
// A run resumed from it (`freeboard run --resume DIR` with the compact file as DIR/checkpoint.h5)
// continues the same physical state, but not bit for bit: rounded kinematics, recomputed forces, a
// fresh integrator history and zero tangential springs are a perturbation of the order of the round-off
// of a float, which the chaos of a fluidised bed amplifies like any other
// (tests/verification/compact_resume_test.cpp measures it). The full checkpoint stays the way to
// continue bit for bit.
//
// Deliberately not here: when to write one (scripts/paper-bed-session.sh) and the resume itself
// (app/run_checkpoint.hpp).
#pragma once

#include <filesystem>

namespace freeboard::io {

// Writes the compact form of the checkpoint file `checkpoint` (full or itself compact) to `compact`,
// atomically. Throws IoError when `checkpoint` is not a checkpoint file.
void write_compact_checkpoint(const std::filesystem::path& checkpoint, const std::filesystem::path& compact);

}  // namespace freeboard::io
