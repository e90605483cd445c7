// Normal and oblique impacts against the analytic linear spring-dashpot (docs/model.md §3 and §7).
//
// Normal: restitution e = exp(-ζπ/sqrt(1-ζ²)) and duration t_c = π/(ω_0 sqrt(1-ζ²)) exactly for the
// linear model, so the measured values may deviate only by the integrator's error at the default
// time step (2.5e-6 s, about t_c/43; tests/verification/dem_restitution_step_test.cpp holds the step
// of the jet runs, 5e-6 s, to a tighter bound). Each impact is repeated from several start gaps, so
// that contacts begin at different points within a step.
// Oblique: in gross sliding the tangential impulse is μ times the normal impulse, J_n = m v_n (1 + e);
// in the sticking limit (μ large, k_t = (2/7) k_n so that the tangential and normal oscillations have
// the same period, e = 1, no tangential damping) the contact point's tangential velocity reverses,
// giving v_t' = (3/7) v_t and ω' = (10/7) v_t / R.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "dem/dem_solver.hpp"
#include "support/approx.hpp"
#include "support/dem_builders.hpp"
#include "support/dem_impacts.hpp"

using namespace freeboard;
using freeboard::testing::approx;
using freeboard::testing::ImpactResult;
using freeboard::testing::run_impact;

namespace {

constexpr double radius = 0.5 * testing::paper_diameter;
const Vec3 box{{0.02, 0.02, 0.02}};

double mass() { return dem::sphere_mass(radius, testing::paper_density); }

ImpactResult particle_pair_impact(double restitution, double start_gap) {
  dem::DemSettings settings = testing::paper_settings(box);
  settings.particle_contact.restitution = restitution;
  const double centre = 0.01;
  dem::Particles p = testing::paper_particles(
      {{{centre - radius - 0.5 * start_gap, centre, centre}}, {{centre + radius + 0.5 * start_gap, centre, centre}}});
  p.velocity[0] = {{0.5, 0.0, 0.0}};
  p.velocity[1] = {{-0.5, 0.0, 0.0}};
  dem::DemSolver solver(settings, std::move(p));
  return run_impact(solver);
}

ImpactResult wall_impact(const dem::DemSettings& settings, const Vec3& velocity, double start_gap = 1e-5) {
  dem::Particles p = testing::paper_particles({{{0.01, radius + start_gap, 0.01}}});
  p.velocity[0] = velocity;
  dem::DemSolver solver(settings, std::move(p));
  return run_impact(solver);
}

}  // namespace

TEST_CASE("normal impact: restitution and contact duration match the linear spring-dashpot",
          "[verification][dem][impact]") {
  for (double e : {0.5, 0.94, 1.0}) {
    CAPTURE(e);
    dem::ContactParameters parameters;
    parameters.restitution = e;
    const double expected_pair_duration = dem::contact_duration(parameters, 0.5 * mass());
    const double expected_wall_duration = dem::contact_duration(parameters, mass());

    // 0.5 %, the bound asked for. Without the contact-event correction (contact_law.hpp) the error
    // would reach 1-2 % at e = 0.5, depending on where in a step the contact begins; the sweep over
    // start gaps below samples that phase.
    for (double start_gap : {1.0e-5, 1.03e-5, 1.07e-5, 1.1e-5, 1.13e-5, 1.17e-5, 1.2e-5}) {
      CAPTURE(start_gap);
      const ImpactResult pair = particle_pair_impact(e, start_gap);
      CHECK(pair.restitution == approx(e, 0.0, 0.005));
      // 1 %: the bound asked for; interpolated crossings are accurate to O(h^2).
      CHECK(pair.duration == approx(expected_pair_duration, 0.0, 0.01));

      dem::DemSettings settings = testing::paper_settings(box);
      settings.wall_contact.restitution = e;
      const ImpactResult wall = wall_impact(settings, {{0.0, -0.5, 0.0}}, start_gap);
      CHECK(wall.restitution == approx(e, 0.0, 0.005));
      CHECK(wall.duration == approx(expected_wall_duration, 0.0, 0.01));
    }
  }
}

TEST_CASE("reference contact numbers of docs/model.md §7", "[verification][dem][impact]") {
  dem::ContactParameters parameters;  // k_n 1000 N/m, e 0.94
  // Tables quote five significant figures.
  CHECK(dem::damping_ratio(0.94) == approx(0.019692, 0.0, 1e-4));
  CHECK(dem::contact_duration(parameters, 0.5 * mass()) == approx(1.0776e-4, 0.0, 1e-4));
  CHECK(dem::contact_duration(parameters, mass()) == approx(1.5240e-4, 0.0, 1e-4));
  CHECK(dem::tangential_half_period(parameters, 0.5 * mass()) == approx(8.145e-5, 0.0, 1e-3));
}

TEST_CASE("oblique wall impact in gross sliding: tangential impulse is μ times the normal impulse",
          "[verification][dem][impact]") {
  dem::DemSettings settings = testing::paper_settings(box);
  const double normal_speed = 0.5, tangential_speed = 5.0;  // far above 3.5 μ (1+e) v_n = 1.0 m/s
  const ImpactResult result = wall_impact(settings, {{tangential_speed, -normal_speed, 0.0}});
  const double e = result.restitution;
  const double normal_impulse = mass() * normal_speed * (1.0 + e);
  const double tangential_impulse = mass() * (tangential_speed - result.velocity_after[0]);
  // 1 %: the spring reaches the Coulomb limit within the first step, a 2 % part of the contact.
  CHECK(tangential_impulse == approx(0.3 * normal_impulse, 0.0, 0.01));
  const double expected_spin = 2.5 * 0.3 * (1.0 + e) * normal_speed / radius;
  // Spin is about -z for motion along +x on a floor with normal +y.
  CHECK(-result.angular_velocity_after[2] == approx(expected_spin, 0.0, 0.01));
}

TEST_CASE("oblique wall impact in the sticking limit: the contact point's tangential velocity reverses",
          "[verification][dem][impact]") {
  dem::DemSettings settings = testing::paper_settings(box);
  settings.wall_contact.restitution = 1.0;
  settings.wall_contact.friction = 10.0;
  settings.wall_contact.tangential_damping_ratio = 0.0;
  settings.wall_contact.tangential_stiffness = 2.0 / 7.0 * settings.wall_contact.normal_stiffness;
  const double tangential_speed = 0.1;
  const ImpactResult result = wall_impact(settings, {{tangential_speed, -0.5, 0.0}});
  // 1 %: phase error of the two oscillators after ~60 AB3 steps is far below this.
  CHECK(result.velocity_after[0] == approx(3.0 / 7.0 * tangential_speed, 0.0, 0.01));
  CHECK(-result.angular_velocity_after[2] == approx(10.0 / 7.0 * tangential_speed / radius, 0.0, 0.01));
}

TEST_CASE("a sphere falling on a frozen sphere rebounds as from a wall, and the frozen one stays put",
          "[verification][dem][impact][frozen]") {
  // A frozen partner has infinite mass: m_eff = m, the restitution is e and the contact lasts the
  // wall's t_c = π / (sqrt(k_n/m) sqrt(1 - ζ²)), not the pair's (m_eff = m/2, shorter by sqrt 2).
  for (double e : {0.5, 0.94}) {
    CAPTURE(e);
    dem::DemSettings settings = testing::paper_settings(box);
    settings.particle_contact.restitution = e;
    const Vec3 target{{0.01, 0.005, 0.01}};
    dem::Particles p = testing::paper_particles({{{0.01, 0.005 + 2.0 * radius + 1.07e-5, 0.01}}, target});
    p.velocity[0] = {{0.0, -0.5, 0.0}};
    p.freeze(1);
    dem::DemSolver solver(settings, std::move(p));
    const ImpactResult result = run_impact(solver);
    dem::ContactParameters parameters = settings.particle_contact;
    // The bounds of the wall impact above: 0.5 % on e, 1 % on the duration.
    CHECK(result.restitution == approx(e, 0.0, 0.005));
    CHECK(result.duration == approx(dem::contact_duration(parameters, mass()), 0.0, 0.01));
    const dem::Particles& after = solver.particles();
    const std::size_t frozen = after.id[0] == 1 ? 0 : 1;
    CHECK(after.is_frozen(frozen));
    // Exactly: no integrator touches it.
    CHECK(after.position[frozen] == target);
    CHECK(after.velocity[frozen] == Vec3{});
    CHECK(after.angular_velocity[frozen] == Vec3{});
  }
}
