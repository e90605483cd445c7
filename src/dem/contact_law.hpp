// Linear spring-dashpot contact with a Coulomb-limited tangential spring (docs/model.md §3 and §4).
//
// Normal force on particle i from partner j, with n the unit vector from i to j, overlap δ > 0 and
// relative contact-point velocity v_ij = v_i - v_j + (R_i ω_i + R_j ω_j) × n:
//   F_n = -k_n δ n - η_n v_n,         η_n = 2 ζ sqrt(m_eff k_n),  ζ = -ln e / sqrt(π² + ln² e),
// which makes the restitution exactly e and the contact last t_c = π / (sqrt(k_n/m_eff) sqrt(1-ζ²)).
// Tangential force from a history spring ξ (the tangential displacement, Cundall & Strack 1979):
//   ξ is projected into the current contact plane, then ξ += v_t Δt,
//   F_t = -k_t ξ - η_t v_t, truncated to |F_t| <= μ |F_n|; when truncated the spring is reset to
//   ξ = -(F_t + η_t v_t)/k_t so that it stays consistent with the sliding force (LAMMPS hooke/history).
// Time staggering of the spring: the stored ξ is the spring at the end of the step being taken. With
// velocity Verlet the forces are evaluated there (v_t is the half-step velocity), so F_t uses it as
// is. With Adams-Bashforth the forces are evaluated at the start of the step (v_t at t_n), so F_t uses
// the spring half an increment back, ξ - (h/2) v_t: the stored spring then advances by the midpoint
// rule and is second order, where using the full increment would lead the oscillation by h/2 and
// make the tangential response first order (2-3 % off the sticking limit at the default step). A
// contact that began during the step is credited with the time since it began, δ / v_n, not a full step.
//
// Contact events. The dashpot force is already η v_n at first touch, so the force jumps when a contact
// begins or ends between two steps; an explicit integrator that samples forces only at the steps then
// gets the impulse of that step wrong by (1/2 - θ) h F_jump, where θ h is the time the contact
// existed within the step (derived for both AB3 and velocity Verlet by summing their weights over the
// jump). That error reaches 1-2 % of the rebound speed at e = 0.5 and the default step. The force loop
// therefore adds, at the evaluation that first sees a contact begin or end, the one-off correction
// (θ - 1/2) F_jump with F_jump = `event_jump` (the dashpot force at zero overlap), which both
// integrators turn into exactly that impulse (their weights sum to one step).
// A wall is a partner of infinite mass and zero radius (m_eff = m_i). Rolling friction is not modelled
// (not in the reference paper's parameter list). The evaluator is a small struct with one pure
// function so that the pair loop in contact_forces.cpp is written once for particles and walls.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/vec3.hpp"

namespace freeboard::dem {

struct ContactParameters {
  double normal_stiffness = 1000.0;       // k_n [N/m]
  double tangential_stiffness = 500.0;    // k_t [N/m]
  double restitution = 0.94;              // e [-]
  double friction = 0.3;                  // μ [-]
  double tangential_damping_ratio = 0.5;  // η_t / η_n [-]
  bool limit_force = false;               // clip an attractive normal force to zero
  friend bool operator==(const ContactParameters&, const ContactParameters&) = default;
};

// ζ of the linear dashpot that gives restitution e (exact for the linear spring-dashpot).
inline double damping_ratio(double restitution) {
  const double log_e = std::log(restitution);
  return -log_e / std::sqrt(M_PI * M_PI + log_e * log_e);
}

// Duration [s] of a normal contact for effective mass m_eff [kg].
inline double contact_duration(const ContactParameters& parameters, double effective_mass) {
  const double zeta = damping_ratio(parameters.restitution);
  return M_PI / (std::sqrt(parameters.normal_stiffness / effective_mass) * std::sqrt(1.0 - zeta * zeta));
}

// Half period [s] of the sticking tangential oscillation, m_t = (2/7) m_eff for solid spheres.
inline double tangential_half_period(const ContactParameters& parameters, double effective_mass) {
  if (parameters.tangential_stiffness <= 0.0) return INFINITY;
  return M_PI * std::sqrt(2.0 / 7.0 * effective_mass / parameters.tangential_stiffness);
}

// The force on particle i of one contact, with the values the evaluator needs precomputed once.
struct LinearSpringDashpot {
  double normal_stiffness;
  double tangential_stiffness;
  double friction;
  double normal_damping_factor;  // 2 ζ sqrt(k_n): η_n = factor * sqrt(m_eff)
  double tangential_damping_ratio;
  bool limit_force;
  double spring_lag = 0.0;  // fraction of this step's spring increment not yet reached when forces are evaluated
  double spring_step_fraction = 1.0;  // fraction of the time step by which the springs advance (Heun starter: 1/2)

  explicit LinearSpringDashpot(const ContactParameters& p)
      : normal_stiffness(p.normal_stiffness),
        tangential_stiffness(p.tangential_stiffness),
        friction(p.friction),
        normal_damping_factor(2.0 * damping_ratio(p.restitution) * std::sqrt(p.normal_stiffness)),
        tangential_damping_ratio(p.tangential_damping_ratio),
        limit_force(p.limit_force) {}

  // η_n [N s/m] of a pair with effective mass m_eff [kg].
  double normal_damping(double effective_mass) const { return normal_damping_factor * std::sqrt(effective_mass); }

  // Returns the force on i [N] and writes the tangential force into `tangential_force` (for the
  // torque, R_i n × F_t). `normal` points from i to its partner; `overlap` [m] > 0; `normal_damping`
  // is η_n of the pair (normal_damping(m_eff), hoisted out so the pair loop can reuse it);
  // `relative_velocity` [m/s] is v_ij at the contact point; `displacement` [m] is updated in place.
  Vec3 force(double overlap, const Vec3& normal, const Vec3& relative_velocity, double normal_damping, double time_step,
             bool is_new_contact, Vec3& displacement, Vec3& tangential_force) const {
    const double normal_speed = dot(relative_velocity, normal);
    const Vec3 tangential_velocity = relative_velocity - normal_speed * normal;

    const double normal_component = signed_normal_force(overlap, normal_speed, normal_damping);
    const Vec3 normal_force = normal_component * normal;

    // Bring the stored spring into the current tangent plane, then extend it by this step's sliding.
    const double spring_step = spring_step_fraction * time_step;
    double increment_time = spring_step;
    if (!is_new_contact) {
      // Projection onto the new tangent plane: the normal turns by ~v h / R ≈ 4e-3 rad per step, so
      // the spring shortens by a relative 1e-5 per step; restoring the length would cost a square
      // root and a division per contact for no measurable change (LAMMPS hooke/history projects too).
      displacement -= dot(displacement, normal) * normal;
    } else {
      // A new contact: it began overlap / v_n ago (at most a step), and the stored spring runs
      // spring_lag steps ahead of the evaluation time.
      const double contact_age = normal_speed > 0.0 ? std::min(spring_step, overlap / normal_speed) : spring_step;
      increment_time = contact_age + spring_lag * spring_step;
    }
    const double lag_time = spring_lag * spring_step;
    displacement += increment_time * tangential_velocity;

    // F_t = -k_t (ξ - lag_time v_t) - η_t v_t, with the two velocity terms folded into one.
    const double tangential_damping = tangential_damping_ratio * normal_damping;
    tangential_force = (-tangential_stiffness) * displacement +
                       (tangential_stiffness * lag_time - tangential_damping) * tangential_velocity;
    if (cap_at_coulomb_limit(tangential_force, normal_component)) {
      displacement =
          tangential_stiffness > 0.0
              ? (-1.0 / tangential_stiffness) * (tangential_force + tangential_damping * tangential_velocity) +
                    lag_time * tangential_velocity
              : Vec3{};
    }
    return normal_force + tangential_force;
  }

  // The dashpot force on i [N] at zero overlap for the current velocities, the jump of a contact
  // event: -η_n v_n n - η_t v_t, the tangential part capped at μ times the normal part. Writes the
  // tangential part into `tangential_jump` (for the torque).
  Vec3 event_jump(const Vec3& normal, const Vec3& relative_velocity, double normal_damping,
                  Vec3& tangential_jump) const {
    const double normal_speed = dot(relative_velocity, normal);
    const double normal_component = signed_normal_force(0.0, normal_speed, normal_damping);
    tangential_jump = (-tangential_damping_ratio * normal_damping) * (relative_velocity - normal_speed * normal);
    cap_at_coulomb_limit(tangential_jump, normal_component);
    return normal_component * normal + tangential_jump;
  }

 private:
  // Normal force along n [N] for overlap δ and approach speed v_n; negative is repulsive (pushes i
  // away from its partner). With limit_force an attractive result is clipped to zero.
  double signed_normal_force(double overlap, double normal_speed, double normal_damping) const {
    const double component = -normal_stiffness * overlap - normal_damping * normal_speed;
    return limit_force && component > 0.0 ? 0.0 : component;
  }

  // Scales `tangential` down to μ |F_n| if it is longer; returns whether it did (the contact slides).
  bool cap_at_coulomb_limit(Vec3& tangential, double normal_component) const {
    const double coulomb_limit = friction * std::fabs(normal_component);
    const double tangential_squared = dot(tangential, tangential);
    if (tangential_squared <= coulomb_limit * coulomb_limit) return false;
    tangential *= coulomb_limit / std::sqrt(tangential_squared);
    return true;
  }
};

}  // namespace freeboard::dem
