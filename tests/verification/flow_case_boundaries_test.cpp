// The boundary conditions of a case file drive the gas solver: a [[boundary]] inflow of two segments
// (the distributor and an orifice whose jet starts at 1 ms and ramps over 2 ms), read by the case-file
// module, must put exactly rho sum(U_s A) into the domain at every stage of the ramp, and the default
// side walls and outlet must close the domain elsewhere.
#include <algorithm>

#include "casefile/case_config.hpp"
#include "flow/gas_solver.hpp"
#include "flow/mass_flux.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using namespace freeboard::flow;
using freeboard::testing::approx;

TEST_CASE("a case file's inflow segments and ramp reach the gas solver", "[flow][verification]") {
  const casefile::CaseConfig config = casefile::read_case_text(R"(
[domain]
size = [0.04, 0.06, 0.01]

[particles]
count = 100

[flow]
cells = [8, 12, 1]
time_step = 5e-4
velocity_relaxation = 0.9

[run]
time_step = 2.5e-6

[[boundary]]
side = "y-low"
kind = "inflow"
  [[boundary.segment]]
  from = [0.0, 0.0, 0.0]
  to = [0.04, 0.0, 0.01]
  superficial_velocity = 0.5
  [[boundary.segment]]
  from = [0.015, 0.0, 0.0]
  to = [0.025, 0.0, 0.01]
  superficial_velocity = 3.0
  start_time = 1e-3
  ramp_time = 2e-3
)",
                                                               "case.toml");
  const StaggeredGrid grid = StaggeredGrid::box(config.flow.cells, config.domain.size);
  GasSolver solver(grid, config.gas, config.boundaries, config.flow.settings, config.domain.gravity);
  solver.initialise(hydrostatic_pressure(grid, config.gas, config.boundaries, config.domain.gravity, 101325.0),
                    CellField(grid, 0.45));
  const InterphaseMomentum no_exchange(grid);
  for (int step = 1; step <= 8; ++step) {
    solver.step(config.flow.time_step, CellField(grid, 0.45), no_exchange);
    const double time = solver.state().time;
    // Before 1 ms the orifice blows with the plate; over the ramp it blends from 0.5 to 3.0 m/s.
    const double jet = 0.5 + (3.0 - 0.5) * std::clamp((time - 1e-3) / 2e-3, 0.0, 1.0);
    // The plate blows at 0.5 m/s except under the orifice, the two columns whose centres (17.5 and
    // 22.5 mm) lie in [15, 25) mm; each inflow face carries rho_P U_s A of the cell above it.
    const double face_area = grid.face_area(Axis::y);
    double expected = 0.0;
    for (int i = 0; i < 8; ++i)
      expected += solver.state().density({i, 0, 0}) * (i == 3 || i == 4 ? jet : 0.5) * face_area;
    INFO("t = " << time << " s, jet " << jet << " m/s");
    // Exact up to round-off of the sum.
    CHECK(boundary_inflow(solver.state(), grid, config.boundaries) == approx(expected, 0.0, 1e-12));
  }
  // Eight steps of 0.5 ms cover the time before the jet, its ramp and the full jet.
  CHECK(solver.state().time == approx(4e-3, 1e-15, 0.0));
}
