// A sphere launched sliding without spin on a plane reaches pure rolling at 5/7 of its speed; a sphere
// rolling against rolling resistance stops at the closed-form distance.
//
// Coulomb friction μ m g decelerates it (v = v0 - μ g t) and spins it up (ω R = (5/2) μ g t) until
// the contact point stops at t* = 2 v0 / (7 μ g), after which v = (5/7) v0 (rigid-body mechanics).
#include <catch2/catch.hpp>

#include <cmath>

#include "dem/dem_solver.hpp"
#include "support/approx.hpp"
#include "support/dem_builders.hpp"
#include "support/dem_impacts.hpp"

using namespace freeboard;
using freeboard::testing::approx;

TEST_CASE("sliding sphere reaches pure rolling at 5/7 of its initial speed", "[verification][dem][rolling]") {
  const testing::SingleThread single_thread;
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

// Rolling resistance, constant directional torque M_r = μ_r R |F_n| against the spin (contact_law.hpp).
// A sphere rolling without slip on the floor (F_n = m g) with the friction force F at the contact
// point opposing its motion: m dv/dt = -F, I dΩ/dt = F R - M_r, and rolling v = R Ω. Eliminating F,
// (I + m R²) dv/dt = -M_r R, so with I = (2/5) m R² the deceleration is a = 5 μ_r g / 7 and the sphere
// stops after d = v0² / (2a) = 7 v0² / (10 μ_r g), at t = v0 / a. The friction needed,
// F = (2/7) μ_r m g, is far below μ m g = 0.3 m g, so the contact sticks throughout.
TEST_CASE("a sphere rolling against rolling resistance stops at the closed-form distance",
          "[verification][dem][rolling]") {
  const testing::SingleThread single_thread;
  const double radius = 0.5 * testing::paper_diameter;
  const double mass = dem::sphere_mass(radius, testing::paper_density);
  const double g = 9.81, rolling_friction = 0.1, v0 = 0.1;
  for (auto integrator : {dem::IntegratorKind::adams_bashforth_3, dem::IntegratorKind::velocity_verlet}) {
    dem::DemSettings settings = testing::paper_settings({{0.03, 0.004, 0.004}}, true);
    settings.time_step = 5e-6;  // the jet runs' step
    settings.integrator = integrator;
    settings.wall_contact.rolling_friction = settings.particle_contact.rolling_friction = rolling_friction;
    dem::Particles p = testing::paper_particles({{{0.002, radius - mass * g / 1000.0, 0.002}}});
    p.velocity[0] = {{v0, 0.0, 0.0}};
    p.angular_velocity[0] = {{0.0, 0.0, -v0 / radius}};
    dem::DemSolver solver(settings, std::move(p));

    const double deceleration = 5.0 * rolling_friction * g / 7.0;
    const double stop_time = v0 / deceleration, distance = v0 * v0 / (2.0 * deceleration);
    while (solver.time() < 1.2 * stop_time) solver.step();
    const dem::Particles& q = solver.particles();
    CAPTURE(int(integrator), q.position[0][0] - 0.002, distance, q.velocity[0][0]);
    // 0.1 %: the tangential spring settles to the sticking force within a few of its periods (0.1 ms
    // of the 0.15 s run) and the capped torque only acts below 5e-5 m/s (measured: -1e-7).
    CHECK(q.position[0][0] - 0.002 == approx(distance, 0.0, 1e-3));
    // At rest: no creep and no reversal once the rotation has stopped.
    CHECK(std::fabs(q.velocity[0][0]) < 1e-4 * v0);
    CHECK(std::fabs(q.angular_velocity[0][2] * radius) < 1e-4 * v0);
  }
}
