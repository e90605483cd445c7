// finished_run_averages: keeps the time averages of a finished run that a resume takes further.
//
// A run that reached its run.end_time can be resumed with a later one (run/run_checkpoint.hpp). Its
// averages then go on accumulating from the same averages.start_time and averages.h5 is rewritten over
// the longer window. The window the run was planned for is often the one a comparison needs (the
// reference bed compares its three jet velocities over 1.0-3.0 s, while the 5.64 m/s run goes on to
// 10 s for eruption statistics), so before the run goes on its averages.h5 is copied to
// averages-<start>-<end>s.h5, named by that window in seconds ("averages-1.0-3.0s.h5").
//
// Deliberately not here: runs stopped or paused before their end time. Their averages are partial
// windows that the resumed run completes, so there is nothing to keep. A run ended early by
// [eruptions] stop_after counts among them: its end was set by a count, not by a planned window.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "casefile/case_config.hpp"

namespace freeboard::run {

// "1.0", "3.0", "0.012": the shortest fixed-point text with at least one decimal that reads back as
// `seconds` exactly, so that two windows never share a file name.
std::string seconds_label(double seconds);

// averages-<start>-<end>s.h5 for the averaging window from `start_time` to `end_time`.
std::filesystem::path window_averages_file_name(double start_time, double end_time);

// When the checkpoint's run (`finished`) had done all its `steps_done` loop steps of `step_length`
// and `resumed` ends later, copies `directory`/averages.h5 (if there is one) atomically to the window's
// file and returns that path; an existing window file is left as it is (it holds the same window).
std::optional<std::filesystem::path> keep_finished_run_averages(const std::filesystem::path& directory,
                                                                const casefile::CaseConfig& finished,
                                                                std::int64_t steps_done, double step_length,
                                                                const casefile::CaseConfig& resumed);

}  // namespace freeboard::run
