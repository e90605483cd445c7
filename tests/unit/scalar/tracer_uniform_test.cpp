// A uniform tracer stays uniform to round-off while the void density changes, because the tracer and its
// carrier density move by the same face fluxes (scalar/README.md, the consistency design).
#include <algorithm>
#include <cmath>

#include "scalar/tracer_transport.hpp"
#include "support/approx.hpp"
#include "support/scalar_builders.hpp"

using namespace freeboard;
using namespace freeboard::scalar;
using namespace freeboard::testing;

namespace {

struct UniformRun {
  double largest_deviation = 0.0;       // max |c - 1| of the uniform tracer over all steps
  double largest_absent = 0.0;          // max |c| of the tracer that is nowhere
  double largest_density_change = 0.0;  // max |m / m0 - 1|, proof that the voidage did change
  double largest_drift = 0.0;           // reported m vs the independent continuity update
};

UniformRun run_uniform(TracerIntegrator integrator) {
  const StaggeredGrid grid = StaggeredGrid::box({8, 6, 1}, Vec3{{0.08, 0.06, 0.01}});
  TracerSettings settings;
  settings.integrator = integrator;
  TracerTransport transport(grid, {false, false, false}, settings, {"uniform", "absent"}, {1.1e-5, 2.0e-5});
  CellField void_density = cell_field(grid, [](const Vec3& x) { return 1.2 * (0.5 + 20.0 * x[0] * x[1]); });
  const CellField initial_density = void_density;
  transport.initialise(void_density, {CellField(grid, 1.0), CellField(grid, 0.0)});

  // Flux scale: a few tenths of a cell's carrier mass per step, so the voidage changes by tens of percent.
  const double time_step = 1e-3;
  const double scale = 0.25 * 0.6 * grid.cell_volume() / time_step;
  FaceVector inflow_one(grid, 1.0);
  FaceVector inflow_zero(grid, 0.0);
  UniformRun run;
  for (int step = 0; step < 40; ++step) {
    const FaceVector flux = breathing_mass_flux(grid, scale, 0.7 * step);
    void_density = continuity_update(grid, void_density, flux, time_step);
    const TracerStepReport report = transport.step(time_step, flux, void_density, {inflow_one, inflow_zero});
    run.largest_drift = std::max(run.largest_drift, report.carrier_density_drift);
    for_each_interior(void_density.layout, [&](const Index3& cell) {
      run.largest_deviation = std::max(run.largest_deviation, std::fabs(transport.mass_fraction(0)(cell) - 1.0));
      run.largest_absent = std::max(run.largest_absent, std::fabs(transport.mass_fraction(1)(cell)));
      run.largest_density_change = std::max(run.largest_density_change,
                                            std::fabs(transport.carrier_density()(cell) / initial_density(cell) - 1.0));
    });
  }
  return run;
}

}  // namespace

TEST_CASE("scalar: a uniform tracer stays uniform to round-off under a changing void density (explicit)",
          "[scalar][unit]") {
  for (TracerIntegrator integrator : {TracerIntegrator::ssp_rk3, TracerIntegrator::heun}) {
    const UniformRun run = run_uniform(integrator);
    // The voidage must really change, or the test could not fail.
    CHECK(run.largest_density_change > 0.2);
    // Round-off: 40 steps of a few ulp each in q / m.
    CHECK(run.largest_deviation < 1e-13);
    // A tracer that is nowhere and never injected has q = 0 and zero rates: exactly zero.
    CHECK(run.largest_absent == 0.0);
    // The library's and the test's continuity updates differ only in summation order.
    CHECK(run.largest_drift < 1e-13);
  }
}

TEST_CASE("scalar: a uniform tracer stays uniform to the solver tolerance on the IMEX path", "[scalar][unit]") {
  const UniformRun run = run_uniform(TracerIntegrator::imex);
  CHECK(run.largest_density_change > 0.2);
  // The implicit stages are solved by SPGMR to relative 1e-10 (the default tolerance), so the stage
  // values, and through the diffusion of their error c, are exact only to that level.
  CHECK(run.largest_deviation < 1e-9);
  CHECK(run.largest_absent == 0.0);
  CHECK(run.largest_drift < 1e-13);
}
