// Compact checkpoints: a run's checkpoint cut down to a file small enough to keep with the code, so
// that a long run can continue in another checkout (the reference bed at 0.02 s: 16 MB
// against 115 MB; the Adams-Bashforth histories, the gas forcing, the forces and the neighbour
// reference are most of the difference, and double precision the rest).
//
// The compact file holds /run unchanged, /checkpoint with the time loop's state, the particles and
// contacts of write_compact_dem_checkpoint (io/dem_checkpoint.hpp: kinematics and tangential springs
// in single precision; no forces or histories), and the gas, bubble-track, time-average and tracer
// groups copied exactly, compressed. Its counters differ from the source's in two:
// `forces_are_current` = 0 (the forces were not kept) and `first_gas_frame` = the number of gas frames
// written so far, because the frames stay where they were written: the eruption analysis of the
// resumed run starts afresh there (run/case_run.cpp).
//
// A run resumed from it (`freeboard run --resume DIR` with the compact file as DIR/checkpoint.h5)
// continues the same physical state, but not bit for bit: the rounding and a first-order start of
// the integrator are a perturbation of the order of a float's round-off (the reference bed at rest:
// kinetic energy changed by 1e-4 over 10 gas steps, rms velocity by 1 % of itself,
// bench/compact-resume.sh), which the chaos of a fluidised bed amplifies like any other
// (tests/verification/compact_resume_test.cpp). The full checkpoint stays the way to continue bit
// for bit.
//
// Deliberately not here: when to write one (scripts/carry-runs.sh) and the resume itself
// (run/run_checkpoint.hpp).
#pragma once

#include <filesystem>

namespace freeboard::io {

// Writes the compact form of the checkpoint file `checkpoint` (full or itself compact) to `compact`,
// atomically. Throws IoError when `checkpoint` is not a checkpoint file.
void write_compact_checkpoint(const std::filesystem::path& checkpoint, const std::filesystem::path& compact);

}  // namespace freeboard::io
