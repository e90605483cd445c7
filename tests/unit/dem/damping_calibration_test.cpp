// The damping calibrated to the discrete integrators (dem/damping_calibration.hpp), the rolling
// resistance torque's cap and the overlap guard's threshold.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/error.hpp"
#include "dem/contact_law.hpp"
#include "dem/damping_calibration.hpp"
#include "dem/dem_solver.hpp"
#include "dem/impact_replica.hpp"
#include "support/approx.hpp"
#include "support/dem_builders.hpp"

using namespace freeboard;
using freeboard::testing::approx;

TEST_CASE("the calibrated damping ratio makes the discrete scheme rebound with e", "[unit][dem][contact]") {
  for (auto integrator : {dem::IntegratorKind::adams_bashforth_3, dem::IntegratorKind::velocity_verlet}) {
    for (double e : {1.0, 0.94, 0.5}) {
      for (double y : {0.05, 0.103, 0.146, 0.3}) {
        CAPTURE(int(integrator), e, y);
        const double zeta = dem::calibrated_damping_ratio(e, y, integrator);
        // Newton converges to round-off.
        CHECK(dem::discrete_restitution(zeta, y, integrator) == approx(e, 1e-12, 0.0));
      }
      // As h -> 0 both schemes tend to the continuous oscillator (velocity Verlet's dashpot, reading the
      // half-step velocity, is off by about ζ y / 2 relative: 1e-6 at e = 0.5 and y = 1e-5).
      CHECK(dem::calibrated_damping_ratio(e, 1e-5, integrator) == approx(dem::damping_ratio(e), 1e-12, 2e-6));
    }
  }
  // AB3's dissipation on the oscillator, about (3π/8) y³ of the rebound speed: 0.129 % at y = 0.1031
  // (the reference wall contact at 5e-6 s) from the principal root.
  CHECK(dem::discrete_restitution(dem::damping_ratio(0.94), 0.1031, dem::IntegratorKind::adams_bashforth_3) / 0.94 ==
        approx(1.0 - 3.0 * M_PI / 8.0 * std::pow(0.1031, 3), 1e-4, 0.0));
}

TEST_CASE("the impact replica reproduces the scheme's events, and the event calibration its mean rebound",
          "[unit][dem][contact]") {
  const auto ab3 = dem::IntegratorKind::adams_bashforth_3;
  // The continuous ζ at the reference wall and pair steps: the particle engine's mean rebound errors,
  // -0.12 % and -0.33 % (dem_restitution_step_test.cpp); the replica must see the same within 0.03 points.
  CHECK(dem::replica_mean_restitution(dem::damping_ratio(0.94), 0.1031, ab3) / 0.94 == approx(1.0 - 1.2e-3, 3e-4, 0.0));
  CHECK(dem::replica_mean_restitution(dem::damping_ratio(0.94), 0.1458, ab3) / 0.94 == approx(1.0 - 3.3e-3, 3e-4, 0.0));
  for (auto integrator : {ab3, dem::IntegratorKind::velocity_verlet}) {
    for (double e : {0.94, 0.7}) {
      CAPTURE(int(integrator), e);
      const double zeta = dem::event_calibrated_damping_ratio(e, 0.1458, integrator);
      // Newton on the replica converges to round-off; the events move ζ off the eigenvalue's root.
      CHECK(dem::replica_mean_restitution(zeta, 0.1458, integrator) == approx(e, 1e-11, 0.0));
      CHECK(zeta != dem::calibrated_damping_ratio(e, 0.1458, integrator));
    }
  }
}

TEST_CASE("the damping table interpolates the calibrated ratio", "[unit][dem][contact]") {
  const dem::DampingTable table(0.94, 0.16, dem::IntegratorKind::adams_bashforth_3);
  for (double y : {0.0, 0.031, 0.1031, 0.1458, 0.16}) {
    CAPTURE(y);
    // 2e-5 of ζ (1e-6 of e): linear interpolation on 256 intervals of data that is only piecewise
    // smooth in y, the replica's contacts lasting a whole number of steps (measured: 7e-6).
    CHECK(table.at(y) ==
          approx(dem::event_calibrated_damping_ratio(0.94, y, dem::IntegratorKind::adams_bashforth_3), 0.0, 2e-5));
  }
  // The linear law reads it per pair; without a step it keeps the continuous damping.
  dem::ContactParameters parameters;
  const double mass = 2.35e-6;
  const dem::LinearSpringDashpot calibrated(parameters, {dem::IntegratorKind::adams_bashforth_3, 5e-6, 0.5 * mass});
  const dem::LinearSpringDashpot continuous(parameters);
  const double y = 5e-6 * std::sqrt(1000.0 / mass);
  CHECK(calibrated.normal_damping(mass) ==
        approx(2.0 * dem::event_calibrated_damping_ratio(0.94, y, dem::IntegratorKind::adams_bashforth_3) *
                   std::sqrt(1000.0 * mass),
               0.0, 2e-5));
  CHECK(continuous.normal_damping(mass) == 2.0 * dem::damping_ratio(0.94) * std::sqrt(1000.0) * std::sqrt(mass));
}

TEST_CASE("the rolling resistance torque opposes the relative spin and cannot reverse it in a step",
          "[unit][dem][contact]") {
  const Vec3 spin{{0.0, 0.0, 30.0}};
  const double inertia = 3.4e-13, h = 5e-6;
  // Far from rest: the full μ_r R |F_n| against the spin.
  const Vec3 torque = dem::rolling_resistance_torque(0.1, 6e-4, 2.3e-5, spin, inertia, h);
  CHECK(torque[2] == approx(-0.1 * 6e-4 * 2.3e-5, 0.0, 1e-14));
  CHECK(torque[0] == 0.0);
  // Near rest: capped at I |ω| / (4h), a quarter of the spin per step.
  const Vec3 slow{{0.0, 0.0, 1e-3}};
  const Vec3 capped = dem::rolling_resistance_torque(0.1, 6e-4, 2.3e-5, slow, inertia, h);
  CHECK(capped[2] == approx(-0.25 * inertia * 1e-3 / h, 0.0, 1e-14));
  CHECK(dem::rolling_resistance_torque(0.1, 6e-4, 2.3e-5, Vec3{}, inertia, h) == Vec3{});
}

TEST_CASE("the overlap guard ends the run at the set fraction of the diameter", "[unit][dem][health]") {
  const double d = testing::paper_diameter;
  // Two particles placed 2 % of a diameter into each other.
  const auto overlapping = [&] {
    return testing::paper_particles({{{5 * d, 5 * d, 5 * d}}, {{5.98 * d, 5 * d, 5 * d}}});
  };
  dem::DemSettings settings = testing::paper_settings({{10 * d, 10 * d, 10 * d}});
  dem::DemSolver lenient(settings, overlapping());
  CHECK_NOTHROW(lenient.step());
  settings.overlap_limit = 0.01;
  dem::DemSolver strict(settings, overlapping());
  try {
    strict.step();
    FAIL("no error for an overlap above contact.overlap_limit");
  } catch (const SolverError& error) {
    CHECK_THAT(error.what(), Catch::Matchers::Contains("contact.overlap_limit = 0.01"));
  }
}
