// run_log: the CSV logs of `freeboard run` (flow_steps.csv, bubbles.csv, ...), opened so that a resumed
// run continues them without gaps or repeats.
//
// The logs are flushed at every snapshot and before every checkpoint, so when a run is killed its logs
// hold at least every row up to the last checkpoint, and possibly rows written after it, the last one
// perhaps cut off mid-line. Resuming from that checkpoint replays those steps, so the log is first cut
// back to the header and the complete rows whose time column is at most the checkpoint's time, rewritten
// atomically, and then opened for appending. Knows files and rows, not what the columns mean.
#pragma once

#include <filesystem>
#include <fstream>
#include <optional>

namespace freeboard::app {

// Opens the log `path`. Without `resume_time`: a new file holding `header` (one line, ending in a
// newline). With it [s]: the existing file cut back as above (a missing file is started afresh), the
// time read from column `time_column` (0-based) of each row. Throws IoError when the file cannot be
// opened or its header differs from `header`.
std::ofstream open_run_log(const std::filesystem::path& path, const char* header, int time_column,
                           std::optional<double> resume_time);

}  // namespace freeboard::app
