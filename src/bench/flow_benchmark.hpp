// flow_benchmark: `freeboard bench flow`, the gas solver's cost per flow step on the reference grid.
//
// The paper's 61 x 148 x 1 grid (200.1 x 532.8 x 9.6 mm), air as an ideal gas, the distributor at
// U_mf = 0.665 m/s superficial and the 9.84 mm orifice (three central columns) at 3.64 m/s, pressure
// outlet on top, no-slip side walls and free-slip front and back (docs/model.md §15). The void fraction is
// bed-like and changes every step: a packed bed of eps = 0.42 up to 0.2 m with a smoothed surface, and a
// bubble of 25 mm radius rising above the orifice at 0.5 m/s that restarts at the distributor when it
// has crossed the surface. beta follows the Ergun form with the slip fixed at U_mf / eps (particles at
// rest), so the drag and its ~1e-4 s relaxation time are those of the real bed. The first 50 steps
// (the jet ramps in over 5 ms) are not timed. Prints key=value lines (bench/README.md).
#pragma once

#include <cstdint>
#include <string>

namespace freeboard::bench {

struct FlowBenchmarkOptions {
  std::int64_t steps = 200;
  // Empty strings and zero relaxations keep the FlowSettings defaults.
  std::string linear_solver;           // "automatic", "direct" or "iterative"
  std::string coupling;                // "simple" or "simplec"
  std::string freeze_pressure_matrix;  // "on" or "off"
  double velocity_relaxation = 0.0;
  double pressure_relaxation = 0.0;
  bool log_steps = false;  // one key=value line per timed step on stdout
  bool quiet = false;
};

int run_flow_benchmark(const FlowBenchmarkOptions& options);

}  // namespace freeboard::bench
