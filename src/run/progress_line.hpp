// ProgressLine: one updating status line on stderr for long runs.
//
// Shows simulated time, steps per second, particle-steps per second and the estimated time to the end,
// at most a few times per second so that printing never costs measurable time. Silent when quiet or
// when stderr is not a terminal: there run/progress_report.hpp writes one plain line per interval
// instead, and run.log has those lines either way.
#pragma once

#include <chrono>
#include <cstdint>

namespace freeboard::run {

class ProgressLine {
 public:
  ProgressLine(bool quiet, double end_time, std::size_t n_particles);
  void update(double time, std::int64_t step);
  void finish();

 private:
  bool m_quiet;
  double m_end_time;
  std::size_t m_n_particles;
  std::chrono::steady_clock::time_point m_start, m_last_print;
  double m_start_time = -1.0;
  std::int64_t m_start_step = 0;
  bool m_printed = false;
};

}  // namespace freeboard::run
