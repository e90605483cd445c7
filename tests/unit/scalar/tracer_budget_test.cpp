// The tracer budget closes to round-off: mass in the domain = initial + injected - outflow, because the
// boundary flows are integrated with the same Runge-Kutta weights as the cell values.
#include <algorithm>
#include <cmath>

#include "scalar/tracer_transport.hpp"
#include "support/approx.hpp"
#include "support/scalar_builders.hpp"

using namespace freeboard;
using namespace freeboard::scalar;
using namespace freeboard::testing;

TEST_CASE("scalar: in-domain tracer mass = initial + injected - outflow over many steps", "[scalar][unit]") {
  const StaggeredGrid grid = StaggeredGrid::box({8, 6, 1}, Vec3{{0.08, 0.06, 0.01}});
  for (TracerIntegrator integrator : {TracerIntegrator::ssp_rk3, TracerIntegrator::heun, TracerIntegrator::imex}) {
    TracerSettings settings;
    settings.integrator = integrator;
    settings.limiter = TvdLimiter::barton;
    TracerTransport transport(grid, {false, false, false}, settings, {"acetone"}, {1.1e-5});
    CellField void_density(grid, 1.2);
    const CellField initial_fraction = cell_field(grid, [](const Vec3& x) { return x[1] < 0.03 ? 0.4 : 0.0; });
    transport.initialise(void_density, {initial_fraction});
    const double initial = transport.budget(0).in_domain;

    const double time_step = 1e-3;
    const double scale = 0.2 * 1.2 * grid.cell_volume() / time_step;
    for (int step = 0; step < 200; ++step) {
      // Injection through the orifice rows for steps 20..119 only, as the caller would schedule it.
      const double injected_fraction = (step >= 20 && step < 120) ? 1.0 : 0.0;
      const FaceVector flux = breathing_mass_flux(grid, scale, 0.3 * step);
      void_density = continuity_update(grid, void_density, flux, time_step);
      transport.step(time_step, flux, void_density, {FaceVector(grid, injected_fraction)});
    }
    const TracerBudget budget = transport.budget(0);
    // Both boundary flows must be substantial, or the balance would be trivial.
    CHECK(budget.injected > 0.5 * initial);
    CHECK(budget.outflow > 0.5 * initial);
    // Round-off: sums of about 10^4 terms of similar size, each exact to an ulp.
    CHECK(budget.in_domain == approx(initial + budget.injected - budget.outflow, 0.0, 1e-13));
  }
}
