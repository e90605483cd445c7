// The one-dimensional impact of impact_replica.hpp.
#include "dem/impact_replica.hpp"

#include <array>

#include "dem/contact_law.hpp"

namespace freeboard::dem {

namespace {

// The state of the replica: overlap δ and its rate u = dδ/dt (> 0 approaching).
struct ImpactState {
  double overlap;
  double speed;
};

// The force on δ at the state, with the event corrections when the contact began or ended since the
// last evaluation (`was_in_contact`); updates `was_in_contact`.
double replica_force(const ImpactState& state, double zeta, double h, bool& was_in_contact) {
  const double eta = 2.0 * zeta, d = state.overlap, u = state.speed;
  const bool touches = d > 0.0;
  double force = touches ? -d - eta * u : 0.0;
  if (touches != was_in_contact) {
    const double theta = event_step_fraction(d, u, h);
    force += (theta - 0.5) * (-eta * u);
    force -= (touches ? 0.5 : -0.5) * h * event_ramp_weight(theta) * (u * (1.0 - eta * eta));
    was_in_contact = touches;
  }
  return force;
}

}  // namespace

double replica_restitution(double damping_ratio, double scaled_step, IntegratorKind integrator, double onset_phase) {
  const double h = scaled_step;
  // Four steps of flight and the phase, as the verification impacts start (dem_restitution_step_test.cpp).
  ImpactState state{-(4.0 + onset_phase) * h, 1.0};
  bool in_contact = false, has_touched = false;
  int steps_after = 0;
  // AB3's history of a flight at constant speed: rates of δ are u, of u zero.
  std::array<double, 2> overlap_rates{1.0, 1.0}, speed_rates{0.0, 0.0};
  double force = replica_force(state, damping_ratio, h, in_contact);  // velocity Verlet's first half kick
  for (int step = 0; step < 100000 && steps_after < 5; ++step) {
    if (integrator == IntegratorKind::adams_bashforth_3) {
      force = replica_force(state, damping_ratio, h, in_contact);
      const ImpactState now = state;
      state.overlap += h * (23.0 * now.speed - 16.0 * overlap_rates[0] + 5.0 * overlap_rates[1]) / 12.0;
      state.speed += h * (23.0 * force - 16.0 * speed_rates[0] + 5.0 * speed_rates[1]) / 12.0;
      overlap_rates = {now.speed, overlap_rates[0]};
      speed_rates = {force, speed_rates[0]};
    } else {
      state.speed += 0.5 * h * force;
      state.overlap += h * state.speed;
      force = replica_force(state, damping_ratio, h, in_contact);
      state.speed += 0.5 * h * force;
    }
    has_touched = has_touched || in_contact;
    if (has_touched && !in_contact) ++steps_after;
  }
  return -state.speed;
}

double replica_mean_restitution(double damping_ratio, double scaled_step, IntegratorKind integrator, int n_phases) {
  double sum = 0.0;
  for (int k = 0; k < n_phases; ++k)
    sum += replica_restitution(damping_ratio, scaled_step, integrator, (k + 0.5) / n_phases);
  return sum / n_phases;
}

}  // namespace freeboard::dem
