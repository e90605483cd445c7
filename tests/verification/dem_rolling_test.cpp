// A sphere launched sliding without spin on a plane reaches pure rolling at 5/7 of its speed.
//
// Coulomb friction μ m g decelerates it (v = v0 - μ g t) and spins it up (ω R = (5/2) μ g t) until
// the contact point stops at t* = 2 v0 / (7 μ g), after which v = (5/7) v0 (rigid-body mechanics).
#include <catch2/catch.hpp>

#include <cmath>

#include "dem/dem_solver.hpp"
#include "support/approx.hpp"
#include "support/dem_builders.hpp"

using namespace freeboard;
using freeboard::testing::approx;

TEST_CASE("sliding sphere reaches pure rolling at 5/7 of its initial speed", "[verification][dem][rolling]") {
  const double radius = 0.5 * testing::paper_diameter;
  const double mass = dem::sphere_mass(radius, testing::paper_density);
  const double g = 9.81, mu = 0.3, v0 = 0.2;
  dem::DemSettings settings = testing::paper_settings({{0.1, 0.02, 0.02}}, true);
  // Start at the static overlap m g / k_n so the normal contact does not ring.
  dem::Particles p = testing::paper_particles({{{0.01, radius - mass * g / 1000.0, 0.01}}});
  p.velocity[0] = {{v0, 0.0, 0.0}};
  dem::DemSolver solver(settings, std::move(p));

  const double expected_time = 2.0 * v0 / (7.0 * mu * g);
  double rolling_time = -1.0;
  while (solver.time() < 2.0 * expected_time) {
    solver.step();
    const auto& q = solver.particles();
    const double slip = q.velocity[0][0] + q.angular_velocity[0][2] * radius;
    if (rolling_time < 0.0 && slip < 1e-3 * v0) rolling_time = solver.time();
  }
  const auto& q = solver.particles();
  // 1 %: after sticking the tangential spring rings at small amplitude around pure rolling.
  CHECK(q.velocity[0][0] == approx(5.0 / 7.0 * v0, 0.0, 0.01));
  CHECK(-q.angular_velocity[0][2] * radius == approx(5.0 / 7.0 * v0, 0.0, 0.01));
  // 1 %: the slip threshold (0.1 % of v0) is reached 0.1 % before t*.
  CHECK(rolling_time == approx(expected_time, 0.0, 0.01));
}
