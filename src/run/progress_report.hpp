// ProgressReport: the periodic progress lines of a run, in run.log and, when stderr is not a terminal
// (nohup, a batch job), on stderr.
//
// A line holds the simulated time, the steps done, the loop steps per second, the particle-steps per
// second and the estimated wall time left, all measured since this start of the run. It is written
// every `interval` of wall clock and whenever asked (at each checkpoint). The estimate aims at the
// end of this start: run.end_time, or the time of its last step under --max-steps if that comes
// first. On a terminal the updating ProgressLine (run/progress_line.hpp) shows the same on stderr, so
// the lines go to stderr only otherwise, and never with --quiet. One line per report, no carriage
// returns.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "run/run_journal.hpp"

namespace freeboard::run {

struct ProgressTarget {
  double end_time = 0.0;  // where this start of the run ends [s]
  std::size_t n_particles = 0;
  std::int64_t dem_steps_per_loop_step = 1;
};

class ProgressReport {
 public:
  ProgressReport(RunJournal& journal, bool to_stderr, ProgressTarget target, double start_time,
                 std::chrono::duration<double> interval = std::chrono::seconds(20));

  // After a step: a line when the interval has passed since the last.
  void update(double time, std::int64_t loop_steps_done);
  // A line now.
  void report(double time, std::int64_t loop_steps_done);
  // The line for `time` after `loop_steps_done` steps in `elapsed` seconds.
  std::string line(double time, std::int64_t loop_steps_done, double elapsed) const;

 private:
  RunJournal& m_journal;
  bool m_to_stderr;
  ProgressTarget m_target;
  double m_start_time;
  std::chrono::duration<double> m_interval;
  std::chrono::steady_clock::time_point m_start, m_last;
};

}  // namespace freeboard::run
