// The key=value summary that `freeboard run` prints on stdout when it stops (scripts and tests parse
// it), and the per-phase wall-time totals behind it.
#pragma once

#include <cstdint>

#include "run/run_context.hpp"

namespace freeboard::run {

// Wall-time totals of this start of the run [s], from the step reports.
struct PhaseSeconds {
  double dem = 0.0, coupling = 0.0, gas = 0.0, tracers = 0.0;
  double outer_iterations = 0.0;
  std::int64_t n_flow_steps = 0;
  void add(const LoopStepReport& report);
};

struct RunEnd {
  const char* status;  // finished, paused or stopped
  bool ended_by_eruptions;
  std::int64_t steps_since_start;  // loop steps of this start of the run
  double wall_seconds;
  double output_seconds;
};

void print_summary(const RunContext& context, const PhaseSeconds& seconds, const RunEnd& end);

}  // namespace freeboard::run
