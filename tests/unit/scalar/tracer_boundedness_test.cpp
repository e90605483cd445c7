// A step profile stays in [0, 1] at every sub-step under the Courant bound, with every limiter and both
// SSP integrators, and its mass is conserved to round-off when the axis is periodic.
#include <cmath>

#include "scalar/tracer_transport.hpp"
#include "support/approx.hpp"
#include "support/scalar_builders.hpp"

using namespace freeboard;
using namespace freeboard::scalar;
using namespace freeboard::testing;

namespace {

const StaggeredGrid grid = StaggeredGrid::box({100, 1, 1}, Vec3{{1.0, 0.01, 0.01}});
constexpr double carrier_density = 1.2;  // [kg/m^3]
constexpr double speed = 1.0;            // [m/s]

FaceVector uniform_flux(double flux) {
  return face_vector(grid, [&](Axis axis, const Index3&, const Vec3&) { return axis == Axis::x ? flux : 0.0; });
}

CellField step_profile() {
  return cell_field(grid, [](const Vec3& x) { return (x[0] > 0.2 && x[0] < 0.45) ? 1.0 : 0.0; });
}

}  // namespace

TEST_CASE("scalar: a step profile advected through a periodic box stays in [0, 1] and keeps its mass",
          "[scalar][unit]") {
  const double flux = carrier_density * speed * grid.face_area(Axis::x);
  for (TvdLimiter limiter : {TvdLimiter::upwind, TvdLimiter::van_leer, TvdLimiter::barton}) {
    for (TracerIntegrator integrator : {TracerIntegrator::ssp_rk3, TracerIntegrator::heun}) {
      INFO("limiter " << int(limiter) << ", integrator " << int(integrator));
      TracerSettings settings;
      settings.limiter = limiter;
      settings.integrator = integrator;
      TracerTransport transport(grid, {true, false, false}, settings, {"step"}, {0.0});
      transport.initialise(CellField(grid, carrier_density), {step_profile()});
      const double initial = transport.budget(0).in_domain;
      double smallest = 1.0, largest = 0.0;
      // One period of travel in 10 flow steps, each sub-cycled at Courant 0.5.
      for (int step = 0; step < 10; ++step) {
        const TracerStepReport report =
            transport.step(0.1, uniform_flux(flux), CellField(grid, carrier_density), {FaceVector(grid, 0.0)});
        CHECK(report.largest_courant_number <= 0.5);
        smallest = std::min(smallest, report.smallest_mass_fraction);
        largest = std::max(largest, report.largest_mass_fraction);
      }
      // Bounds to round-off: the SSP stages are convex combinations of bounded forward-Euler steps.
      CHECK(smallest >= -1e-14);
      CHECK(largest <= 1.0 + 1e-14);
      // The plateau survives a period with a limiter; upwind smears it (both stay bounded either way).
      if (limiter != TvdLimiter::upwind) CHECK(largest > 0.99);
      // Periodic: nothing enters or leaves, the sum of 100 similar values is exact to a few ulp.
      CHECK(transport.budget(0).in_domain == approx(initial, 0.0, 1e-13));
    }
  }
}

TEST_CASE("scalar: inflow of c = 1 into a tracer-free box with an outlet stays in [0, 1]", "[scalar][unit]") {
  const double flux = carrier_density * speed * grid.face_area(Axis::x);
  for (TvdLimiter limiter : {TvdLimiter::upwind, TvdLimiter::van_leer, TvdLimiter::barton}) {
    TracerSettings settings;
    settings.limiter = limiter;
    TracerTransport transport(grid, {false, false, false}, settings, {"jet"}, {1.1e-5});
    transport.initialise(CellField(grid, carrier_density), {step_profile()});
    double smallest = 1.0, largest = 0.0;
    for (int step = 0; step < 6; ++step) {
      const TracerStepReport report =
          transport.step(0.1, uniform_flux(flux), CellField(grid, carrier_density), {FaceVector(grid, 1.0)});
      smallest = std::min(smallest, report.smallest_mass_fraction);
      largest = std::max(largest, report.largest_mass_fraction);
    }
    CHECK(smallest >= -1e-14);
    CHECK(largest <= 1.0 + 1e-14);
    // The inflow front has travelled 0.6 m; 0.4 m behind it (cell 20) even upwind's smearing,
    // sqrt(u dx t) ~ 0.05 m, leaves c = 1 to better than 1e-6.
    CHECK(transport.mass_fraction(0)({20, 0, 0}) == approx(1.0, 1e-6, 0.0));
    // The initial tracer-free gap, now at 0.6..0.8 m, is still there: upwind SSP-RK3 smears its edges by
    // sqrt(2 (u dx / 2) t) ~ 0.08 m, which leaves about 0.2 in the middle; limited schemes far less.
    CHECK(transport.mass_fraction(0)({70, 0, 0}) < (limiter == TvdLimiter::upwind ? 0.25 : 0.05));
  }
}
