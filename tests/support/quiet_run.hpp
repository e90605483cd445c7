// quiet_run: the options of a test's run into `directory`: quiet (no progress lines), one start of at
// most `max_steps` time-loop steps (0: to run.end_time), as the run, resume and journal tests use them.
#pragma once

#include <cstdint>
#include <filesystem>

#include "run/case_run.hpp"

namespace freeboard::testing {

inline run::RunOptions quiet_run_options(const std::filesystem::path& directory, std::int64_t max_steps = 0) {
  run::RunOptions options;
  options.output_directory = directory;
  options.quiet = true;
  options.max_steps = max_steps;
  return options;
}

}  // namespace freeboard::testing
