// snapshot_analysis: `freeboard analyse DIR`, the diagnostics of a run taken again from its saved
// snapshots, for runs made without them or to try another threshold or averaging window.
//
// Reads DIR/particles_NNNNNN.h5 in order (the gas in /gas, the particles, the case in /run/case_text)
// and gives each snapshot to the same diagnostics the run uses on the fly (src/diagnostics):
//   - a bubble frame (diagnostics/bubble_frame.hpp) with the tracker advanced from frame to frame:
//     bubbles.csv and bed_surface.csv as a run writes them (analyse/bubble_log.hpp), and bubble_tracks.csv,
//     one row per track: id, frames, first and last time, mean equivalent diameter, rise velocity;
//   - a sample of the time averages (diagnostics/time_averages.hpp) after the start time, weighted by
//     the time since the previous snapshot: averages.h5 (io/average_fields.hpp).
// The threshold and start time default to the case's [bubbles] threshold and [averages] start_time.
// Everything goes to DIR/from-snapshots/, each file written atomically. With snapshots at every bubble
// frame (or gas step) the results equal the run's own to round-off. Does not step anything.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace freeboard::analyse {

struct AnalysisOptions {
  std::filesystem::path run_directory;
  std::optional<double> threshold;       // void fraction above which a cell is bubble [-]
  std::optional<double> averages_start;  // [s]
  bool quiet = false;
  std::string command_line;
};

// Returns 0; throws CaseError for a directory without snapshots or an option out of range, IoError for
// an unreadable snapshot.
int analyse_snapshots(const AnalysisOptions& options);

}  // namespace freeboard::analyse
