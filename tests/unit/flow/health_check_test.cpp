// The gas solver's health checks: a Courant number above the limit, non-convergence and NaN end the
// step with a SolverError naming the step, the place and the value.
#include <limits>

#include "core/error.hpp"
#include "support/approx.hpp"
#include "support/flow_builders.hpp"

using namespace freeboard;
using namespace freeboard::flow;
using Catch::Matchers::Contains;

namespace {

struct JetBox {
  StaggeredGrid grid = StaggeredGrid::box({4, 6, 1}, Vec3{{0.04, 0.06, 0.01}});
  BoundarySet boundaries;
  JetBox() {
    BoundaryCondition& inflow = boundaries.at(Axis::y, Side::low);
    inflow.kind = BoundaryKind::inflow;
    inflow.segments.push_back({Vec3{{0.0, 0.0, 0.0}}, Vec3{{1.0, 0.0, 1.0}}, 5.0, 0.0, 0.0});
    boundaries.at(Axis::y, Side::high).kind = BoundaryKind::outlet;
    for (Side side : {Side::low, Side::high}) boundaries.at(Axis::z, side).slip = WallSlip::free_slip;
  }
};

}  // namespace

TEST_CASE("a Courant number above the limit ends the step naming the face and the value", "[flow][unit]") {
  JetBox box;
  FlowSettings settings;
  settings.cfl_limit = 0.5;  // 5 m/s through 10 mm cells in 2 ms is a Courant number of 1
  GasSolver solver(box.grid, testing::incompressible_gas(1.8e-5), box.boundaries, settings, Vec3{});
  solver.initialise(CellField(box.grid, 101325.0), CellField(box.grid, 1.0));
  REQUIRE_THROWS_WITH(solver.step(2e-3, CellField(box.grid, 1.0), InterphaseMomentum(box.grid)),
                      Contains("flow step 1") && Contains("Courant number") && Contains("y-face") &&
                          Contains("cfl_limit = 0.5"));
}

TEST_CASE("non-convergence ends the step naming the residual and the worst cell", "[flow][unit]") {
  JetBox box;
  FlowSettings settings;
  settings.max_outer_iterations = 1;
  settings.mass_tolerance = 1e-12;
  GasSolver solver(box.grid, testing::incompressible_gas(1.8e-5), box.boundaries, settings, Vec3{});
  solver.initialise(CellField(box.grid, 101325.0), CellField(box.grid, 1.0));
  REQUIRE_THROWS_WITH(solver.step(1e-4, CellField(box.grid, 1.0), InterphaseMomentum(box.grid)),
                      Contains("did not converge in 1 outer iterations") && Contains("tolerance 1e-12") &&
                          Contains("in cell ("));
}

TEST_CASE("a NaN in the inputs ends the step instead of propagating", "[flow][unit]") {
  JetBox box;
  GasSolver solver(box.grid, testing::incompressible_gas(1.8e-5), box.boundaries, FlowSettings{}, Vec3{});
  solver.initialise(CellField(box.grid, 101325.0), CellField(box.grid, 1.0));
  InterphaseMomentum interphase(box.grid);
  interphase.explicit_source[Axis::y]({1, 3, 0}) = std::numeric_limits<double>::quiet_NaN();
  REQUIRE_THROWS_WITH(solver.step(1e-4, CellField(box.grid, 1.0), interphase),
                      Contains("flow step 1") && Contains("y-momentum equation at face (1, 3, 0)") &&
                          Contains("NaN or infinite source"));
}
