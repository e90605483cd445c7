// dem_run: `freeboard run` for a particle-only case (issue 2; the gas joins in src/coupling later).
//
// Sequence: build the initial particles (fill or saved bed), then step to run.end_time writing particle
// snapshots every output.snapshot_interval with an XDMF index, and at the end (or on SIGINT/SIGTERM,
// after the current step) the final snapshot `final.h5` (a saved bed that later cases can start from
// via particles.initial_bed) and a full-state checkpoint `checkpoint.h5`. Every file is written to a
// temporary name and renamed. Prints key=value lines with the totals when done.
#pragma once

#include <filesystem>
#include <string>

#include "casefile/case_config.hpp"

namespace freeboard::app {

struct RunOptions {
  std::filesystem::path output_directory;
  int threads = 1;
  bool quiet = false;
  std::string command_line;
};

// Returns 0 when the run reached its end time, 130 when stopped by a signal (outputs written).
int run_dem_case(const casefile::CaseConfig& config, const RunOptions& options);

}  // namespace freeboard::app
