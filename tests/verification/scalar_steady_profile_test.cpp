// Steady 1D advection-diffusion against the analytic exponential profile at two Peclet numbers.
//
// Uniform flow u along x through [0, L]; the gas enters at x = 0 carrying c_b = 0 (Danckwerts: advective
// inflow, no diffusive flux) and leaves at x = L, where the tracer's mass fraction is fixed at c_w = 1 for
// diffusion. The steady solution of u c' = D c'' with these conditions is c = exp(Pe (x / L - 1)),
// Pe = u L / D: the tracer diffuses in against the flow from the outlet and the flow carries it back.
// Marching the transient to steady state on three grids gives the observed order: 2 for the TVD limiters
// (the profile is smooth and monotone, so they stay in their second-order branch), 1 for upwind.
#include <cmath>

#include "scalar/tracer_transport.hpp"
#include "support/approx.hpp"
#include "support/scalar_builders.hpp"

using namespace freeboard;
using namespace freeboard::scalar;
using namespace freeboard::testing;

namespace {

constexpr double length = 1.0;   // L [m]
constexpr double speed = 1.0;    // u [m/s]
constexpr double density = 1.2;  // m = eps rho, uniform [kg/m^3]

double exact(double x, double peclet) { return std::exp(peclet * (x / length - 1.0)); }

struct SteadyResult {
  double relative_error = 0.0;   // sum |c - c_exact| / sum c_exact over the cells
  double last_change = 0.0;      // largest |c^(n+1) - c^n| in the last flow step
  double budget_residual = 0.0;  // |in_domain - (injected - outflow)| / injected
};

SteadyResult steady_profile(int n_cells, TvdLimiter limiter, double peclet, TracerIntegrator integrator) {
  const StaggeredGrid grid = StaggeredGrid::box({n_cells, 1, 1}, Vec3{{length, 0.01, 0.01}});
  const double diffusivity = speed * length / peclet;
  TracerSettings settings;
  settings.limiter = limiter;
  settings.integrator = integrator;
  TracerTransport transport(grid, {false, false, false}, settings, {"tracer"}, {diffusivity});
  transport.fix_mass_fraction_on_side(0, {Axis::x, true, 1.0});
  transport.initialise(CellField(grid, density), {CellField(grid, 0.0)});
  const FaceVector flux = face_vector(grid, [&](Axis axis, const Index3&, const Vec3&) {
    return axis == Axis::x ? density * speed * grid.face_area(Axis::x) : 0.0;
  });
  // The slowest transient decays like exp(-(u^2 / (4 D) + D pi^2 / L^2) t); e^-28 = 7e-13 of it is left.
  const double decay_rate = speed * speed / (4.0 * diffusivity) + diffusivity * M_PI * M_PI / (length * length);
  const double duration = 28.0 / decay_rate;
  const int n_steps = 200;
  SteadyResult result;
  CellField previous = transport.mass_fraction(0);
  for (int step = 0; step < n_steps; ++step) {
    transport.step(duration / n_steps, flux, CellField(grid, density), {FaceVector(grid, 0.0)});
    if (step == n_steps - 1)
      for_each_interior(previous.layout, [&](const Index3& cell) {
        result.last_change = std::max(result.last_change, std::fabs(transport.mass_fraction(0)(cell) - previous(cell)));
      });
    previous = transport.mass_fraction(0);
  }
  double error = 0.0, norm = 0.0;
  for_each_interior(previous.layout, [&](const Index3& cell) {
    const double expected = exact(grid.cell_centre(cell)[0], peclet);
    error += std::fabs(previous(cell) - expected);
    norm += expected;
  });
  result.relative_error = error / norm;
  const TracerBudget budget = transport.budget(0);
  // Relative to the cumulative flows, whose difference in_domain is: their round-off is what remains.
  result.budget_residual = std::fabs(budget.in_domain - (budget.injected - budget.outflow)) / budget.injected;
  return result;
}

}  // namespace

TEST_CASE("scalar: steady advection-diffusion matches the exponential profile at the expected order",
          "[scalar][verification]") {
  // Pe 5: a profile across the whole domain; Pe 40: a boundary layer L / 40 thick at the outlet, one to
  // four cells wide on the grids below (cell Peclet 1 to 0.25).
  for (double peclet : {5.0, 40.0}) {
    for (TvdLimiter limiter : {TvdLimiter::upwind, TvdLimiter::van_leer, TvdLimiter::barton}) {
      const SteadyResult coarse = steady_profile(40, limiter, peclet, TracerIntegrator::ssp_rk3);
      const SteadyResult medium = steady_profile(80, limiter, peclet, TracerIntegrator::ssp_rk3);
      const SteadyResult fine = steady_profile(160, limiter, peclet, TracerIntegrator::ssp_rk3);
      const double order = std::log2(medium.relative_error / fine.relative_error);
      INFO("Pe " << peclet << ", limiter " << int(limiter) << ": errors " << coarse.relative_error << " "
                 << medium.relative_error << " " << fine.relative_error << ", orders "
                 << std::log2(coarse.relative_error / medium.relative_error) << " " << order);
      // Steady to far below the discretisation error.
      CHECK(fine.last_change < 1e-10);
      // The budget closes to round-off with the diffusive inflow through the fixed side counted as injected.
      CHECK(fine.budget_residual < 1e-11);
      CHECK(fine.relative_error < medium.relative_error);
      CHECK(medium.relative_error < coarse.relative_error);
      if (limiter == TvdLimiter::upwind) {
        // First order: numerical diffusion u dx / 2 against D.
        CHECK(order > 0.85);
        CHECK(order < 1.15);
      } else {
        // Second order: the smooth exponential keeps r near 1, where psi(r) = 1 + O(dx). Van Leer at Pe 40
        // is still pre-asymptotic on these grids (measured 1.68 then 1.83), hence 1.75.
        CHECK(order > 1.75);
        CHECK(order < 2.3);
      }
      WARN("steady profile Pe " << peclet << " limiter " << int(limiter) << ": L1 errors " << coarse.relative_error
                                << ", " << medium.relative_error << ", " << fine.relative_error << ", order " << order);
    }
  }
}

TEST_CASE("scalar: the IMEX path reaches the same steady profile with a fixed side", "[scalar][verification]") {
  // The implicit diffusion sees the fixed side through the affine operator and its homogeneous
  // Jacobian; both integrators converge to the same discrete steady state, to the Newton tolerance.
  const double explicit_error = steady_profile(80, TvdLimiter::van_leer, 5.0, TracerIntegrator::ssp_rk3).relative_error;
  const SteadyResult imex = steady_profile(80, TvdLimiter::van_leer, 5.0, TracerIntegrator::imex);
  CHECK(imex.relative_error == approx(explicit_error, 1e-6, 0.0));
  CHECK(imex.budget_residual < 1e-9);
}
