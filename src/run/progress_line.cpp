// ProgressLine: rate and ETA from the wall clock since the first update.
#include "run/progress_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace freeboard::run {

ProgressLine::ProgressLine(bool quiet, double end_time, std::size_t n_particles)
    : m_quiet(quiet || !isatty(fileno(stderr))),
      m_end_time(end_time),
      m_n_particles(n_particles),
      m_start(std::chrono::steady_clock::now()),
      m_last_print(m_start) {}

void ProgressLine::update(double time, std::int64_t step) {
  if (m_quiet) return;
  const auto now = std::chrono::steady_clock::now();
  if (m_start_time < 0.0) {
    m_start_time = time;
    m_start_step = step;
    m_start = now;
    return;
  }
  if (now - m_last_print < std::chrono::milliseconds(250)) return;
  m_last_print = now;
  const double elapsed = std::chrono::duration<double>(now - m_start).count();
  const double steps_per_second = double(step - m_start_step) / elapsed;
  const double simulated_rate = (time - m_start_time) / elapsed;
  const double eta = simulated_rate > 0.0 ? (m_end_time - time) / simulated_rate : 0.0;
  std::fprintf(stderr, "\rt = %.5f s of %.5f s | %.0f steps/s | %.3g particle-steps/s | ETA %.0f s   ", time,
               m_end_time, steps_per_second, steps_per_second * double(m_n_particles), eta);
  std::fflush(stderr);
  m_printed = true;
}

void ProgressLine::finish() {
  if (m_printed) std::fprintf(stderr, "\n");
}

}  // namespace freeboard::run
