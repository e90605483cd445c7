// run_log: the CSV logs of `freeboard run` (flow_steps.csv, bubbles.csv, ...), opened so that a resumed
// run continues them without gaps or repeats.
//
// The logs are flushed at every snapshot and before every checkpoint, so when a run is killed its logs
// hold at least every row up to the last checkpoint, and possibly rows written after it, the last one
// perhaps cut off mid-line. Resuming from that checkpoint replays those steps, so the log is first cut
// back to the header and the complete rows of the steps up to the checkpoint's, rewritten atomically,
// and then opened for appending. A row belongs to those steps when its time is below the checkpoint's
// time plus half a step: rows carry the clock of the solver that wrote them (the gas clock for the
// bubble rows, the DEM clock for the checkpoint), and the two clocks sum the same steps in different
// increments, so at the checkpoint's own step they differ by round-off (3e-11 s at 3 s) either way.
// Knows files and rows, not what the columns mean.
#pragma once

#include <filesystem>
#include <fstream>
#include <optional>

namespace freeboard::run {

// Where a resumed run picks up its logs: the checkpoint's time and the length of the run's step [s].
struct LogResume {
  double time;
  double step_length;
};

// Opens the log `path`. Without `resume`: a new file holding `header` (one line, ending in a newline).
// With it: the existing file cut back as above (a missing file is started afresh), the time read from
// column `time_column` (0-based) of each row. Throws IoError when the file cannot be opened or its
// header differs from `header`.
std::ofstream open_run_log(const std::filesystem::path& path, const char* header, int time_column,
                           std::optional<LogResume> resume);

}  // namespace freeboard::run
