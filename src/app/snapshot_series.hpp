// snapshot_series: the saved snapshots of a run, in order, and the case that wrote them; what every
// `freeboard analyse` form reads first.
//
// The snapshots are DIR/particles_NNNNNN.h5 from 0 up to the first missing number; the case is the one
// stored in the first of them (/run/case_text). A directory without snapshot 0, or a particle-only run
// (run.model = "dem", no /gas), is bad input (CaseError naming the directory). Deliberately not here:
// reading the fields of each snapshot (io/gas_fields.hpp, io/particle_snapshot.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "casefile/case_config.hpp"

namespace freeboard::app {

struct SnapshotSeries {
  std::vector<std::filesystem::path> paths;
  std::string case_text;
  casefile::CaseConfig config;
};

// `command` names the command in messages ("analyse", "analyse vortices").
SnapshotSeries read_snapshot_series(const std::filesystem::path& run_directory, const std::string& command);

}  // namespace freeboard::app
