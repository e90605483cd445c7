// finished_run_averages: see finished_run_averages.hpp.
#include "run/finished_run_averages.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "io/atomic_file.hpp"

namespace freeboard::run {

std::string seconds_label(double seconds) {
  char text[64];
  for (int decimals = 1; decimals <= 17; ++decimals) {
    std::snprintf(text, sizeof(text), "%.*f", decimals, seconds);
    if (std::strtod(text, nullptr) == seconds) return text;
  }
  // Below 1e-17 s no fixed-point text with 17 decimals is exact; the round-trip form is.
  std::snprintf(text, sizeof(text), "%.17g", seconds);
  return text;
}

std::filesystem::path window_averages_file_name(double start_time, double end_time) {
  return "averages-" + seconds_label(start_time) + "-" + seconds_label(end_time) + "s.h5";
}

std::optional<std::filesystem::path> keep_finished_run_averages(const std::filesystem::path& directory,
                                                                const casefile::CaseConfig& finished,
                                                                std::int64_t steps_done, double step_length,
                                                                const casefile::CaseConfig& resumed) {
  // Whole steps, as the time loop counts them: the end time is a sum of steps, not an exact multiple.
  const std::int64_t finished_steps = std::llround(finished.run.end_time / step_length);
  const std::int64_t resumed_steps = std::llround(resumed.run.end_time / step_length);
  const auto averages = directory / "averages.h5";
  if (steps_done < finished_steps || resumed_steps <= finished_steps || !std::filesystem::exists(averages))
    return std::nullopt;
  const auto kept = directory / window_averages_file_name(finished.averages.start_time, finished.run.end_time);
  if (std::filesystem::exists(kept)) return kept;
  const auto temporary = io::temporary_path(kept);
  std::filesystem::copy_file(averages, temporary, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::rename(temporary, kept);
  return kept;
}

}  // namespace freeboard::run
