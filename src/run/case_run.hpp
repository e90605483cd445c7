// case_run: `freeboard run`, the time loop of a case with its outputs, checkpoints and resumption.
//
// Sequence: build the Simulation of the case (run/simulation.hpp) from the initial particles, or from
// OUT/checkpoint.h5 with --resume; then step to run.end_time (or until the on-the-fly eruption analysis
// has [eruptions] stop_after eruptions) writing
//   - a snapshot particles_NNNNNN.h5 every output.snapshot_interval (particles, and /gas for the
//     coupled model) with the XDMF index particles.xmf appended after each;
//   - with output.gas_frame_interval > 0 (coupled), a gas frame gas_NNNNNN.h5 (/gas with the cell
//     particle velocity, and the tracers; no particles) at every multiple of it, indexed in gas.xmf;
//   - the full-state checkpoint checkpoint.h5 every output.checkpoint_interval (run/run_checkpoint.hpp);
//   - for the coupled model, one line per gas step in flow_steps.csv (outer iterations, residuals,
//     Courant number, wall time of DEM, coupling and gas, and the tracer integrator's statistics);
//   - with tracers, their mass budget (in the domain, injected, out through the outlet) at every
//     snapshot in tracer_budget.csv;
//   - with bubbles.interval > 0, every bubble of every frame with its track id in bubbles.csv and the
//     bed surface (mean, lowest, highest) in bed_surface.csv;
//   - with averages.start_time before the end, the time averages so far in averages.h5 at every
//     snapshot and at the end;
//   - with [eruptions] on_the_fly, the eruption tables eruptions.csv, release_classes.csv and
//     eruptions.h5 of the gas frames so far at every checkpoint and at the end (analyse/eruption_monitor.hpp);
// and at the end, on SIGINT/SIGTERM (after the current step) or after --max-steps steps of this
// invocation: final.h5 (a snapshot that later cases can start from via particles.initial_bed) and
// checkpoint.h5. A step that fails its health checks (NaN, overlap, a diverging gas solve) stops the
// run with the error and leaves the last good checkpoint in place. Every file is written to a
// temporary name and renamed (the XDMF indexes and logs grow in place). run.log records each start of
// the run: banner, progress, warnings and the stop reason (run/run_journal.hpp). Prints key=value
// lines with the totals when done. The writers and their timing: run/output_schedule.hpp.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "casefile/case_config.hpp"

namespace freeboard::run {

struct RunOptions {
  std::filesystem::path output_directory;
  int threads = 1;
  bool quiet = false;
  std::string command_line;
  bool resume = false;          // continue from output_directory/checkpoint.h5
  std::int64_t max_steps = 0;   // stop (with a checkpoint) after this many time-loop steps; 0 = no limit
  std::string taken_over_lock;  // the stale holder of the output folder's lock this run took over, if any
};

// Returns 0 when the run reached its end time or --max-steps, 130 when stopped by a signal (outputs
// written). Throws CaseError for a checkpoint that does not belong to the case.
int run_case(const casefile::CaseConfig& config, const RunOptions& options);

}  // namespace freeboard::run
