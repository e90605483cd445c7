// vortex_analysis: `freeboard analyse vortices DIR`, the freeboard vortices of a run found and tracked
// in its saved snapshots.
//
// Reads the gas frames DIR/gas_NNNNNN.h5 in order when the run wrote them, else DIR/particles_NNNNNN.h5
// (app/snapshot_series.hpp, as `freeboard analyse` does), and
// gives the gas of each to the one vortex-frame function (diagnostics/vortex_frame.hpp: the masked
// plane, Gamma1/Gamma2/lambda_ci, cores, tracks, counter-rotating pairs), the tracker and the pair
// history carried from frame to frame. Writes DIR/from-snapshots/vortex_cores.csv, vortex_tracks.csv,
// vortex_pairs.csv (app/vortex_tables.hpp) and vortices.h5 with the same tables (/vortices/cores,
// /tracks, /pairs; the parameters as attributes of /vortices; /run), each atomically, and prints
// key=value lines. The options override VortexParameters' defaults. Does not step anything.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace freeboard::app {

struct VortexAnalysisOptions {
  std::filesystem::path run_directory;
  std::optional<double> void_threshold;   // a cell is gas above it [-], in (0, 1)
  std::optional<int> gamma_radius;        // half-width of the Graftieaux window [cells], >= 1
  std::optional<int> min_core_cells;      // >= 1
  bool quiet = false;
  std::string command_line;
};

// Returns 0; throws CaseError for a directory without snapshots or an option out of range (naming the
// option and value), IoError for an unreadable snapshot.
int analyse_vortices(const VortexAnalysisOptions& options);

}  // namespace freeboard::app
