// Hertz-Mindlin normal impacts against the Hertz solution (docs/model.md §3b).
//
// Elastic (e = 1): the contact lasts t_c = 2.868 (m_eff² / (R_eff E_eff² v))^(1/5). Damped: the
// restitution of the δ^(1/4) dashpot does not depend on the impact speed and is that of the
// nondimensional impact x'' = -x^(3/2) - c x^(1/4) x', c = 2 sqrt(5/6) |β| sqrt(3/2), integrated here
// with RK4 at a step that converges it to 1e-6 (it returns the set e to that accuracy). The DEM runs at
// the jet runs' step, 5e-6 s, with E = 1e7 Pa, ν = 0.25, which makes t_c 1.4e-4 s (wall) and 1.0e-4
// s (pair) at 1 m/s, close to the linear reference contact, and at 0.5 m/s.
#include <catch2/catch.hpp>

#include <cmath>

#include "dem/dem_solver.hpp"
#include "support/approx.hpp"
#include "support/dem_builders.hpp"
#include "support/dem_impacts.hpp"

using namespace freeboard;
using freeboard::testing::approx;

namespace {

constexpr double radius = 0.5 * testing::paper_diameter;
const Vec3 box{{0.02, 0.02, 0.02}};

dem::DemSettings hertz_settings(dem::IntegratorKind integrator, double restitution) {
  dem::DemSettings settings = testing::paper_settings(box);
  settings.time_step = 5e-6;
  settings.integrator = integrator;
  for (dem::ContactParameters* contact : {&settings.particle_contact, &settings.wall_contact}) {
    contact->law = dem::ContactLawKind::hertz_mindlin;
    contact->young_modulus = 1e7;
    contact->poisson_ratio = 0.25;
    contact->restitution = restitution;
  }
  return settings;
}

testing::ImpactResult hertz_impact(const dem::DemSettings& settings, bool with_wall, double speed, double start_gap) {
  dem::Particles p = testing::impact_particles(with_wall, speed, start_gap, 0.01);
  dem::DemSolver solver(settings, std::move(p));
  return testing::run_impact(solver);
}

// Restitution of the nondimensional damped Hertz impact (header paragraph), RK4 at step 1e-4.
double reference_restitution(double e) {
  const double log_e = std::log(e);
  const double c = 2.0 * std::sqrt(5.0 / 6.0) * -log_e / std::sqrt(log_e * log_e + M_PI * M_PI) * std::sqrt(1.5);
  const auto acceleration = [c](double x, double v) {
    return x > 0.0 ? -std::pow(x, 1.5) - c * std::pow(x, 0.25) * v : 0.0;
  };
  double x = 0.0, v = 1.0;
  const double h = 1e-4;
  for (int step = 0; step < 100000; ++step) {
    const double k1x = v, k1v = acceleration(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acceleration(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acceleration(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acceleration(x + h * k3x, v + h * k3v);
    const double next_x = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double next_v = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (step > 0 && next_x <= 0.0) return -(v + (next_v - v) * x / (x - next_x));
    x = next_x;
    v = next_v;
  }
  return NAN;
}

}  // namespace

TEST_CASE("Hertz impact, elastic: contact duration of the Hertz solution", "[verification][dem][impact][hertz]") {
  const testing::SingleThread single_thread;
  const double mass = dem::sphere_mass(radius, testing::paper_density);
  for (auto integrator : {dem::IntegratorKind::adams_bashforth_3, dem::IntegratorKind::velocity_verlet}) {
    const dem::DemSettings settings = hertz_settings(integrator, 1.0);
    for (bool with_wall : {true, false}) {
      for (double speed : {0.5, 1.0}) {
        const double effective_mass = with_wall ? mass : 0.5 * mass;
        const double effective_radius = with_wall ? radius : 0.5 * radius;
        const double expected =
            dem::hertz_contact_duration(settings.wall_contact, effective_mass, effective_radius, speed);
        const double e_eff = dem::effective_young_modulus(settings.wall_contact);
        // The closed form's constant, to its four digits.
        CHECK(
            expected ==
            approx(2.868 * std::pow(effective_mass * effective_mass / (effective_radius * e_eff * e_eff * speed), 0.2),
                   0.0, 2e-4));
        const testing::ImpactResult result = hertz_impact(settings, with_wall, speed, 2e-5);
        CAPTURE(int(integrator), with_wall, speed, result.duration, expected, result.restitution);
        // 0.5 %: interpolated crossings at ~25 steps per contact (measured: within 0.09 %).
        CHECK(result.duration == approx(expected, 0.0, 5e-3));
        // 0.5 %: the integrators' own error on the elastic Hertz spring at this step (measured: AB3
        // -0.13 % to -0.29 %, its dissipation growing with the tangent stiffness; velocity Verlet 0.01 %).
        CHECK(result.restitution == approx(1.0, 0.0, 5e-3));
      }
    }
  }
}

TEST_CASE("Hertz impact, damped: the restitution of the δ^(1/4) dashpot", "[verification][dem][impact][hertz]") {
  const testing::SingleThread single_thread;
  for (double e : {0.94, 0.7}) {
    const double expected = reference_restitution(e);
    // The LIGGGHTS coefficient reproduces the set e (to the reference's convergence, 1e-6).
    CHECK(expected == approx(e, 0.0, 1e-6));
    for (auto integrator : {dem::IntegratorKind::adams_bashforth_3, dem::IntegratorKind::velocity_verlet}) {
      const dem::DemSettings settings = hertz_settings(integrator, e);
      for (bool with_wall : {true, false}) {
        double largest_error = 0.0;
        for (double speed : {0.5, 1.0})
          for (int phase = 0; phase < 10; ++phase) {
            const double start_gap = 2e-5 + phase / 10.0 * settings.time_step * speed;
            const testing::ImpactResult result = hertz_impact(settings, with_wall, speed, start_gap);
            largest_error = std::max(largest_error, std::fabs(result.restitution / expected - 1.0));
          }
        CAPTURE(int(integrator), e, with_wall, largest_error);
        // 1.5 %: the integrators' error at this step, not calibrated for the Hertz law; the dashpot
        // force grows as (time since first touch)^(1/4), which the schemes sample coarsely. Measured,
        // over where in a step the contact begins: AB3 0.21 % (wall) and 0.40 % (pair) at e = 0.94,
        // 0.54 % and 0.86 % at e = 0.7; velocity Verlet 0.08 %, 0.11 %, 0.72 %, 1.00 %.
        CHECK(largest_error < 1.5e-2);
      }
    }
  }
}
