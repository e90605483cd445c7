#include "run/progress_report.hpp"

#include <algorithm>
#include <cstdio>

namespace freeboard::run {

ProgressReport::ProgressReport(RunJournal& journal, bool to_stderr, ProgressTarget target, double start_time,
                               std::chrono::duration<double> interval)
    : m_journal(journal),
      m_to_stderr(to_stderr),
      m_target(target),
      m_start_time(start_time),
      m_interval(interval),
      m_start(std::chrono::steady_clock::now()),
      m_last(m_start) {}

std::string ProgressReport::line(double time, std::int64_t loop_steps_done, double elapsed) const {
  const double seconds = std::max(elapsed, 1e-9);
  const double steps_per_second = double(loop_steps_done) / seconds;
  const double particle_steps_per_second =
      steps_per_second * double(m_target.dem_steps_per_loop_step) * double(m_target.n_particles);
  const double simulated_rate = (time - m_start_time) / seconds;
  const double eta = simulated_rate > 0.0 ? std::max(m_target.end_time - time, 0.0) / simulated_rate : 0.0;
  char text[256];
  std::snprintf(text, sizeof(text),
                "t = %.6f s of %.6f s, %lld steps in %.0f s, %.3g steps/s, %.3g particle-steps/s, ETA %.0f s", time,
                m_target.end_time, static_cast<long long>(loop_steps_done), elapsed, steps_per_second,
                particle_steps_per_second, eta);
  return text;
}

void ProgressReport::report(double time, std::int64_t loop_steps_done) {
  m_last = std::chrono::steady_clock::now();
  const std::string text = line(time, loop_steps_done, std::chrono::duration<double>(m_last - m_start).count());
  m_journal.progress(text);
  if (m_to_stderr) {
    std::fprintf(stderr, "progress: %s\n", text.c_str());
    std::fflush(stderr);
  }
}

void ProgressReport::update(double time, std::int64_t loop_steps_done) {
  if (std::chrono::steady_clock::now() - m_last >= m_interval) report(time, loop_steps_done);
}

}  // namespace freeboard::run
