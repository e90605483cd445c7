// OutputSchedule: what the time loop of `freeboard run` writes after a step, as a list of writers.
//
// Each writer declares when it writes (its cadence), what (`write`), what it adds at the end of the
// run (`write_at_end`) and what it does when a run is resumed from a checkpoint (`resume`: re-index
// the files kept, replay an analysis, ...). The time loop only asks the schedule to act after each step;
// the schedule runs the due writers in the order they were added, so the order of the list is the
// order of the files on disk at a step (the logs before the snapshot, the snapshot before the
// checkpoint). Cadences, with h the step length and t the time after the step:
//   - every_step: after every step;
//   - nth_multiple: when t >= (count + first_multiple) * interval - h/2, count being the outputs
//     written so far (a counter kept in the checkpoint, io::TimeLoopState::counters); the count is
//     raised before the write, so the writer sees the number including its own output;
//   - next_multiple: when t >= next_time - h/2, next_time then the first multiple of the interval
//     after t + h/2 (so an interval changed on a resume takes effect at once, and a resumed run
//     starts from its own time);
//   - at_end: only at the end.
// Half a step of slack, because times are sums of steps and miss the multiples by round-off.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "run/simulation.hpp"

namespace freeboard::run {

struct Cadence {
  enum class Kind { every_step, nth_multiple, next_multiple, at_end };
  Kind kind = Kind::at_end;
  double interval = 0.0;          // [s]
  std::int64_t* count = nullptr;  // nth_multiple
  int first_multiple = 0;         // nth_multiple: 0 when an output falls on t = 0
  double next_time = 0.0;         // next_multiple [s]
};

// Whether an output is due at `time` [s] with steps of `step_length` [s].
bool is_due(const Cadence& cadence, double time, double step_length);
// Moves the cadence past an output written at `time`.
void advance(Cadence& cadence, double time, double step_length);
// The first multiple of `interval` after `time` + step_length/2 [s].
double next_multiple_after(double time, double interval, double step_length);

struct OutputWriter {
  std::string name;
  Cadence cadence;
  bool writes_at_start = false;                      // a fresh run writes it before its first step
  std::function<void(const LoopStepReport&)> write;  // a due step (an empty report at the start)
  std::function<void()> write_at_end;                // may be empty
  std::function<void()> resume;                      // may be empty
  bool is_timed = true;                              // counts as output wall time
};

class OutputSchedule {
 public:
  void add(OutputWriter writer);
  // Before the first step: a fresh run writes its start outputs; a resumed run resumes every writer and
  // starts next_multiple cadences from `time`.
  void start(bool is_resumed, double time, double step_length);
  // After a step that ended at `time`: every due writer, in order.
  void after_step(const LoopStepReport& report, double time, double step_length);
  // At the end: every writer's write_at_end, in order.
  void finish();
  // The names of the writers due at `time`, in order (nothing is written).
  std::vector<std::string> due_writers(double time, double step_length) const;
  // Wall time spent in timed writes [s].
  double output_seconds() const { return m_output_seconds; }

 private:
  void timed(const OutputWriter& writer, const std::function<void()>& write);

  std::vector<OutputWriter> m_writers;
  double m_output_seconds = 0.0;
};

}  // namespace freeboard::run
