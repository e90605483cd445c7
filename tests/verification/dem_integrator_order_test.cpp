// Convergence order of the particle integrators on a smooth problem: a particle in a harmonic well.
//
// x'' = -ω² (x - x0) has the exact solution x0 + A cos(ω t); the largest error over one period is
// measured for steps T/40 ... T/320 (the error at the end of a whole period alone would hide the phase
// error of a symplectic scheme, which enters there only quadratically). Adams-Bashforth 3 with its Heun starter must converge at third order, velocity
// Verlet at second order (docs/model.md §6).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "dem/dem_solver.hpp"
#include "support/approx.hpp"
#include "support/dem_builders.hpp"

using namespace freeboard;
using freeboard::testing::approx;

namespace {

double error_after_one_period(dem::IntegratorKind integrator, int steps_per_period) {
  const double radius = 0.5 * testing::paper_diameter;
  const double mass = dem::sphere_mass(radius, testing::paper_density);
  const double stiffness = 1.0;  // [N/m] of the well
  const double omega = std::sqrt(stiffness / mass);
  const double period = 2.0 * M_PI / omega;
  const Vec3 centre{{0.05, 0.05, 0.05}};
  const double amplitude = 1e-3;

  dem::DemSettings settings = testing::paper_settings({{0.1, 0.1, 0.1}});
  settings.integrator = integrator;
  settings.time_step = period / steps_per_period;
  dem::Particles p = testing::paper_particles({centre + Vec3{{amplitude, 0.0, 0.0}}});
  dem::DemSolver solver(settings, std::move(p));
  solver.set_external_forces([&](dem::Particles& q) { q.force[0] += -stiffness * (q.position[0] - centre); });
  double largest = 0.0;
  for (int step = 0; step < steps_per_period; ++step) {
    solver.step();
    const double exact = amplitude * std::cos(omega * solver.time());
    largest = std::max(largest, std::fabs(solver.particles().position[0][0] - centre[0] - exact));
  }
  return largest;
}

double observed_order(dem::IntegratorKind integrator) {
  double previous = error_after_one_period(integrator, 40);
  double rate = 0.0;
  for (int n : {80, 160, 320}) {
    const double current = error_after_one_period(integrator, n);
    rate = std::log2(previous / current);
    previous = current;
  }
  return rate;
}

}  // namespace

TEST_CASE("Adams-Bashforth 3 converges at third order", "[verification][dem][integrator]") {
  // 0.1: the asymptotic range is reached by T/160; a second-order starter would give 2.0.
  CHECK(observed_order(dem::IntegratorKind::adams_bashforth_3) == approx(3.0, 0.1, 0.0));
}

TEST_CASE("velocity Verlet converges at second order", "[verification][dem][integrator]") {
  CHECK(observed_order(dem::IntegratorKind::velocity_verlet) == approx(2.0, 0.1, 0.0));
}
