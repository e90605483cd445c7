// snapshot_series: the saved snapshots of a run, in order, and the case that wrote them; what every
// `freeboard analyse` form reads first.
//
// The snapshots are DIR/particles_NNNNNN.h5 from the lowest number present (0, unless the run was
// resumed from a compact checkpoint elsewhere) up to the first missing number, or, for the analyses
// that need the gas alone, the gas frames DIR/gas_NNNNNN.h5 when the run wrote any (output.
// gas_frame_interval: denser in time, a twentieth of the size); the case is the one stored in the first
// of them (/run/case_text). A directory without snapshots, or a particle-only run
// (run.model = "dem", no /gas), is bad input (CaseError naming the directory). Deliberately not here:
// reading the fields of each snapshot (io/gas_fields.hpp, io/particle_snapshot.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "casefile/case_config.hpp"

namespace freeboard::analyse {

struct SnapshotSeries {
  std::vector<std::filesystem::path> paths;
  bool is_gas_frames = false;  // gas_NNNNNN.h5 rather than particles_NNNNNN.h5
  std::string case_text;
  casefile::CaseConfig config;
};

// Which files a series is made of.
enum class SeriesSource {
  particle_snapshots,  // particles_NNNNNN.h5 (particles and gas)
  gas_frames_if_any,   // gas_NNNNNN.h5 when gas_000000.h5 exists, else the particle snapshots
};

// `command` names the command in messages ("analyse", "analyse vortices").
SnapshotSeries read_snapshot_series(const std::filesystem::path& run_directory, const std::string& command,
                                    SeriesSource source = SeriesSource::particle_snapshots);

}  // namespace freeboard::analyse
