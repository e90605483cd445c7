#include "run/output_schedule.hpp"

#include <chrono>
#include <cmath>

#include "core/wall_clock.hpp"

namespace freeboard::run {

bool is_due(const Cadence& cadence, double time, double step_length) {
  switch (cadence.kind) {
    case Cadence::Kind::every_step: return true;
    case Cadence::Kind::nth_multiple:
      return cadence.interval > 0.0 &&
             time >= double(*cadence.count + cadence.first_multiple) * cadence.interval - 0.5 * step_length;
    case Cadence::Kind::next_multiple: return cadence.interval > 0.0 && time >= cadence.next_time - 0.5 * step_length;
    case Cadence::Kind::at_end: return false;
  }
  return false;
}

double next_multiple_after(double time, double interval, double step_length) {
  return std::ceil((time + 0.5 * step_length) / interval) * interval;
}

void advance(Cadence& cadence, double time, double step_length) {
  if (cadence.kind == Cadence::Kind::nth_multiple) ++*cadence.count;
  if (cadence.kind == Cadence::Kind::next_multiple)
    cadence.next_time = next_multiple_after(time, cadence.interval, step_length);
}

void OutputSchedule::add(OutputWriter writer) { m_writers.push_back(std::move(writer)); }

void OutputSchedule::timed(const OutputWriter& writer, const std::function<void()>& write) {
  if (!writer.is_timed) return write();
  const auto start = std::chrono::steady_clock::now();
  write();
  m_output_seconds += seconds_since(start);
}

void OutputSchedule::start(bool is_resumed, double time, double step_length) {
  const LoopStepReport none;
  for (OutputWriter& writer : m_writers) {
    if (is_resumed) {
      if (writer.resume) writer.resume();
      if (writer.cadence.kind == Cadence::Kind::next_multiple && writer.cadence.interval > 0.0)
        writer.cadence.next_time = next_multiple_after(time, writer.cadence.interval, step_length);
    } else if (writer.writes_at_start && writer.cadence.interval > 0.0) {
      advance(writer.cadence, time, step_length);
      timed(writer, [&] { writer.write(none); });
    }
  }
}

void OutputSchedule::after_step(const LoopStepReport& report, double time, double step_length) {
  for (OutputWriter& writer : m_writers) {
    if (!is_due(writer.cadence, time, step_length)) continue;
    advance(writer.cadence, time, step_length);
    timed(writer, [&] { writer.write(report); });
  }
}

void OutputSchedule::finish() {
  for (const OutputWriter& writer : m_writers)
    if (writer.write_at_end) timed(writer, writer.write_at_end);
}

std::vector<std::string> OutputSchedule::due_writers(double time, double step_length) const {
  std::vector<std::string> names;
  for (const OutputWriter& writer : m_writers)
    if (is_due(writer.cadence, time, step_length)) names.push_back(writer.name);
  return names;
}

}  // namespace freeboard::run
