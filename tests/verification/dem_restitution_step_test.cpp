// Restitution at the time step the reference bed's jet runs use, 5e-6 s (cases/paper-bed/jet-*.toml),
// against the set coefficient (docs/model.md §3a).
//
// With the damping calibrated to the integrator and its contact events (contact.damping =
// "calibrated", the default) each normal impact must rebound with e to 0.05 % for e = 0.94, 0.8 and
// 0.7, particle-wall and particle-particle, with Adams-Bashforth 3 and velocity Verlet, wherever in a
// step the contact begins (20 start gaps spread over one step's travel). The part of the error that
// depends on that phase grows with ζ y²: at e = 0.5 it reaches 0.10 % (AB3) and 0.14 % (velocity
// Verlet, pairs; bound 0.15 %). A bouncing particle's apex heights follow the rebound speeds, so over 10
// bounces they must stay within 2 n × 0.05 % of the exact sequence. A head-on impact of two unequal
// particles must give the closed-form velocities of momentum conservation and e and last
// t_n = π / (ω_0 sqrt(1 - ζ²)) with m_eff = m_1 m_2 / (m_1 + m_2).
#include <catch2/catch.hpp>

#include <cmath>

#include "dem/dem_solver.hpp"
#include "support/approx.hpp"
#include "support/dem_builders.hpp"
#include "support/dem_impacts.hpp"

using namespace freeboard;
using freeboard::testing::approx;

namespace {

constexpr double jet_time_step = 5e-6;  // [s], cases/paper-bed/jet-*.toml
constexpr double radius = 0.5 * testing::paper_diameter;
// A small box keeps the cell grid, which every neighbour-list build visits, small.
const Vec3 box{{0.006, 0.008, 0.006}};

dem::DemSettings jet_settings(dem::IntegratorKind integrator, double restitution) {
  dem::DemSettings settings = testing::paper_settings(box);
  settings.time_step = jet_time_step;
  settings.integrator = integrator;
  settings.particle_contact.restitution = settings.wall_contact.restitution = restitution;
  return settings;
}

// Restitution of a wall impact at 1 m/s, or of a pair closing at 1 m/s, from `start_gap` [m].
double impact_restitution(const dem::DemSettings& settings, bool with_wall, double start_gap) {
  dem::Particles p = testing::impact_particles(with_wall, 1.0, start_gap, 0.003);
  dem::DemSolver solver(settings, std::move(p));
  return testing::run_impact(solver).restitution;
}

// Rebound speed [m/s] of the continuous linear spring-dashpot under gravity g [m/s²] pressing the
// particle into the wall: δ'' + 2ζω δ' + ω² δ = g, δ(0) = 0, δ'(0) = v_in, until δ returns to zero.
double rebound_speed_under_gravity(double speed_in, double omega, double zeta, double g) {
  const double damped = omega * std::sqrt(1.0 - zeta * zeta);
  const double a = -g / (omega * omega), b = (speed_in + zeta * omega * a) / damped;
  const auto overlap = [&](double t) {
    return g / (omega * omega) + std::exp(-zeta * omega * t) * (a * std::cos(damped * t) + b * std::sin(damped * t));
  };
  // The overlap changes sign once between a quarter and one and a quarter half periods.
  double low = 0.5 * M_PI / damped, high = 1.25 * M_PI / damped;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double middle = 0.5 * (low + high);
    (overlap(middle) > 0.0 ? low : high) = middle;
  }
  const double t = 0.5 * (low + high), dt = 1e-9 * t;
  return -(overlap(t + dt) - overlap(t - dt)) / (2.0 * dt);
}

}  // namespace

TEST_CASE("calibrated damping: restitution to 0.05 % per impact at the jet runs' step",
          "[verification][dem][impact][restitution]") {
  const testing::SingleThread single_thread;
  for (auto integrator : {dem::IntegratorKind::adams_bashforth_3, dem::IntegratorKind::velocity_verlet}) {
    for (double e : {0.94, 0.8, 0.7, 0.5}) {
      // 0.05 %, the bound asked for, down to e = 0.7 (measured: at most 0.025 % with AB3, 0.047 % with
      // velocity Verlet); 0.15 % at e = 0.5 (header paragraph).
      const double tolerance = e == 0.5 ? 1.5e-3 : 5e-4;
      const dem::DemSettings settings = jet_settings(integrator, e);
      for (bool with_wall : {true, false}) {
        double largest_error = 0.0;
        for (int phase = 0; phase < 20; ++phase) {
          const double start_gap = 2e-5 + phase / 20.0 * jet_time_step * 1.0;  // 1 m/s closing speed
          const double measured = impact_restitution(settings, with_wall, start_gap);
          largest_error = std::max(largest_error, std::fabs(measured / e - 1.0));
        }
        CAPTURE(int(integrator), e, with_wall, largest_error);
        CHECK(largest_error < tolerance);
      }
    }
  }
}

TEST_CASE("continuous damping at the jet runs' step: the scheme's own error",
          "[verification][dem][impact][restitution]") {
  const testing::SingleThread single_thread;
  // The reference paper's plain scheme: AB3 with the continuous ζ loses (3π/8) y³ of the rebound speed
  // per impact, 0.13 % for the wall (y = 0.103), 0.36 % for a pair (y = 0.146), plus or minus up to
  // 0.25 % with the phase of the contact in a step. Measured: means -0.12 % and -0.33 %.
  dem::DemSettings settings = jet_settings(dem::IntegratorKind::adams_bashforth_3, 0.94);
  settings.particle_contact.damping = settings.wall_contact.damping = dem::NormalDamping::continuous;
  for (bool with_wall : {true, false}) {
    double mean_error = 0.0;
    for (int phase = 0; phase < 20; ++phase)
      mean_error += (impact_restitution(settings, with_wall, 2e-5 + phase / 20.0 * jet_time_step) / 0.94 - 1.0) / 20.0;
    CAPTURE(with_wall);
    // 0.03 percentage points: the start-up transient of AB3 at the contact's onset and end.
    CHECK(mean_error == approx(with_wall ? -1.2e-3 : -3.3e-3, 3e-4, 0.0));
  }
}

TEST_CASE("bouncing particle at the jet runs' step: apex heights follow e^(2n) h0",
          "[verification][dem][impact][restitution]") {
  const testing::SingleThread single_thread;
  const double g = 9.81, e = 0.94, drop_height = 3e-3;  // gap below the particle at release [m]
  const double mass = dem::sphere_mass(radius, testing::paper_density);
  const double omega = std::sqrt(1000.0 / mass), zeta = dem::damping_ratio(e);
  for (auto integrator : {dem::IntegratorKind::adams_bashforth_3, dem::IntegratorKind::velocity_verlet}) {
    dem::DemSettings settings = jet_settings(integrator, e);
    settings.gravity = {{0.0, -g, 0.0}};
    dem::DemSolver solver(settings, testing::paper_particles({{{0.003, radius + drop_height, 0.003}}}));
    double speed = std::sqrt(2.0 * g * drop_height);  // of the exact sequence, at each impact
    double previous_velocity = 0.0;
    for (int bounce = 1; bounce <= 10;) {
      solver.step();
      const dem::Particles& p = solver.particles();
      const double velocity = p.velocity[0][1];
      if (previous_velocity > 0.0 && velocity <= 0.0 && testing::impact_gap(p) > 0.0) {
        // In flight the schemes are exact for the parabola, so the apex is gap + v²/(2g) at any step.
        const double apex = testing::impact_gap(p) + velocity * velocity / (2.0 * g);
        speed = rebound_speed_under_gravity(speed, omega, zeta, g);
        const double exact = speed * speed / (2.0 * g);
        CAPTURE(int(integrator), bounce, apex, exact, drop_height * std::pow(e, 2 * bounce));
        // 2 n x 0.05 %: the height goes with the square of the rebound speeds (measured after 10
        // bounces: AB3 +0.003 %, velocity Verlet -0.002 %).
        CHECK(apex == approx(exact, 0.0, 2.0 * bounce * 5e-4));
        // Gravity during the 0.15 ms contacts (g t_c = 1.5 mm/s against 0.13-0.24 m/s impacts) lowers
        // the exact sequence below e^(2n) h0, by 0.43 % after 10 bounces; 0.6 % covers it.
        CHECK(exact == approx(drop_height * std::pow(e, 2 * bounce), 0.0, 6e-3));
        ++bounce;
      }
      previous_velocity = velocity;
    }
  }
}

TEST_CASE("head-on impact of unequal particles: closed-form velocities and duration",
          "[verification][dem][impact][restitution]") {
  const testing::SingleThread single_thread;
  const double radius_1 = 0.6e-3, radius_2 = 0.9e-3, density_1 = 2600.0, density_2 = 1200.0;
  const double m1 = dem::sphere_mass(radius_1, density_1), m2 = dem::sphere_mass(radius_2, density_2);
  const double v1 = 0.6, v2 = -0.4;
  for (auto integrator : {dem::IntegratorKind::adams_bashforth_3, dem::IntegratorKind::velocity_verlet}) {
    for (double e : {0.94, 0.7}) {
      for (int phase = 0; phase < 5; ++phase) {
        const double start_gap = 2e-5 + phase / 5.0 * jet_time_step * (v1 - v2);
        dem::Particles p;
        p.add(0, 0, radius_1, m1, {{0.003 - radius_1 - 0.5 * start_gap, 0.003, 0.003}});
        p.add(1, 0, radius_2, m2, {{0.003 + radius_2 + 0.5 * start_gap, 0.003, 0.003}});
        p.velocity[0] = {{v1, 0.0, 0.0}};
        p.velocity[1] = {{v2, 0.0, 0.0}};
        dem::DemSolver solver(jet_settings(integrator, e), std::move(p));
        const testing::ImpactResult result = testing::run_impact(solver);
        const dem::Particles& q = solver.particles();

        const double momentum = m1 * v1 + m2 * v2;
        const double after_1 = (momentum - m2 * e * (v1 - v2)) / (m1 + m2);
        const double after_2 = (momentum + m1 * e * (v1 - v2)) / (m1 + m2);
        CAPTURE(int(integrator), e, phase);
        // Pairs exchange exactly opposite forces: momentum to round-off.
        CHECK(m1 * q.velocity[0][0] + m2 * q.velocity[1][0] == approx(momentum, 1e-15, 1e-12));
        // 0.05 % of e (v1 - v2), the restitution bound, in each velocity.
        CHECK(q.velocity[0][0] == approx(after_1, 5e-4 * e * (v1 - v2), 0.0));
        CHECK(q.velocity[1][0] == approx(after_2, 5e-4 * e * (v1 - v2), 0.0));
        dem::ContactParameters parameters;
        parameters.restitution = e;
        // 1 %: the contact ends are interpolated between steps (O(h²)).
        CHECK(result.duration == approx(dem::contact_duration(parameters, m1 * m2 / (m1 + m2)), 0.0, 0.01));
      }
    }
  }
}
