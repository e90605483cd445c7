// Linear spring-dashpot contact with a Coulomb-limited tangential spring (docs/model.md §3, §3a and §4).
//
// Normal force on particle i from partner j, with n the unit vector from i to j, overlap δ > 0 and
// relative contact-point velocity v_ij = v_i - v_j + (R_i ω_i + R_j ω_j) × n:
//   F_n = -k_n δ n - η_n v_n,         η_n = 2 ζ sqrt(m_eff k_n),  ζ = -ln e / sqrt(π² + ln² e),
// which makes the restitution of the continuous oscillator exactly e and the contact last
// t_c = π / (sqrt(k_n/m_eff) sqrt(1-ζ²)); the calibrated damping below replaces ζ by the ratio that
// gives e for the integrator at the run's step.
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
// With calibrated damping (NormalDamping::calibrated, docs/model.md §3a) the correction also removes
// the next term of the same sum: the force's rate s = v_n (k_n - η_n²/m_eff) jumps from zero at the
// event, which costs an impulse ∓ (h²/2) B2(θ) s, B2(θ) = θ² - θ + 1/6 (Euler-Maclaurin for a ramp
// sampled at nodes offset by θ h), up to 0.1 % of the rebound speed at y = ω_0 h = 0.146; and η_n is
// chosen for the integrator at the run's step (dem/damping_calibration.hpp), so that the discrete
// scheme itself rebounds with e. NormalDamping::continuous keeps the continuous ζ and the first-order
// correction alone (the reference paper's plain scheme).
// A wall is a partner of infinite mass and zero radius (m_eff = m_i, R_eff = R_i). The evaluator is a
// small struct with one pure function so that the pair loop in contact_forces.cpp is written once for
// particles and walls, and for this law and the Hertz-Mindlin law of hertz_mindlin.hpp; the
// tangential spring and the Coulomb cap below are shared by both. Rolling resistance
// (rolling_resistance_torque) is applied by the pair loop.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/vec3.hpp"
#include "dem/damping_calibration.hpp"
#include "dem/integrators.hpp"

namespace freeboard::dem {

enum class ContactLawKind { linear_spring_dashpot, hertz_mindlin };

// How the linear law's dashpot is chosen: for the discrete integrator at the run's step (exact e per
// impact at that step) or for the continuous oscillator (exact as h -> 0; the paper's plain scheme).
enum class NormalDamping { calibrated, continuous };

struct ContactParameters {
  double normal_stiffness = 1000.0;       // k_n [N/m]
  double tangential_stiffness = 500.0;    // k_t [N/m]
  double restitution = 0.94;              // e [-]
  double friction = 0.3;                  // μ [-]
  double tangential_damping_ratio = 0.5;  // η_t / η_n [-]
  bool limit_force = false;               // clip an attractive normal force to zero
  ContactLawKind law = ContactLawKind::linear_spring_dashpot;
  NormalDamping damping = NormalDamping::calibrated;  // linear law only
  double young_modulus = 1.0e7;                       // E [Pa], Hertz-Mindlin only
  double poisson_ratio = 0.25;                        // ν [-], Hertz-Mindlin only
  double rolling_friction = 0.0;                      // μ_r [-]; 0 = no rolling resistance
  double impact_speed = 1.0;  // [m/s], the speed at which the time-step rule takes the Hertz contact time
  friend bool operator==(const ContactParameters&, const ContactParameters&) = default;
};

// The discrete scheme of the run, to which the linear law calibrates its damping: integrator, step h
// [s] and the smallest effective mass [kg] of a pair (which sets the largest ω_0 h). time_step = 0:
// no scheme known, the damping is the continuous one.
struct StepScheme {
  IntegratorKind integrator = IntegratorKind::adams_bashforth_3;
  double time_step = 0.0;
  double smallest_effective_mass = 0.0;
};

// What the pair loop knows of one pair before it evaluates the law, computed once per pair (or per
// row for equal partners): effective mass m_eff [kg] and radius R_eff [m] (R_i for a wall), and the
// law's damping constant (the linear law's η_n [N s/m]; Hertz-Mindlin's γ_n / (R_eff δ)^(1/4)).
struct PairConstants {
  double effective_mass;
  double effective_radius;
  double damping;
};

// How the stored tangential spring is stepped (see the header paragraph): the fraction of this step's
// increment not yet reached when forces are evaluated, and the fraction of the step by which the
// springs advance (Heun starter: 1/2).
struct SpringStepping {
  double spring_lag = 0.0;
  double spring_step_fraction = 1.0;
};

// θ of a contact that began (overlap > 0) or ended (overlap <= 0, the gap is -overlap) since the last
// evaluation: the fraction of the step spent in contact, from the overlap or gap and the normal speed
// (> 0 approaching). 1/2, which means no correction, when the speed gives no estimate, as for
// particles placed overlapping.
inline double event_step_fraction(double overlap, double normal_speed, double time_step) {
  if (overlap > 0.0) return normal_speed > 0.0 ? std::min(1.0, overlap / (normal_speed * time_step)) : 0.5;
  return normal_speed < 0.0 ? std::max(0.0, 1.0 - overlap / (normal_speed * time_step)) : 0.5;
}

// B2(θ) = θ² - θ + 1/6, the weight of the ramp term of the event correction (header paragraph).
inline double event_ramp_weight(double step_fraction) {
  return step_fraction * step_fraction - step_fraction + 1.0 / 6.0;
}

// Scales `tangential` down to μ |F_n| if it is longer; returns whether it did (the contact slides).
inline bool cap_at_coulomb_limit(Vec3& tangential, double friction, double normal_component) {
  const double coulomb_limit = friction * std::fabs(normal_component);
  const double tangential_squared = dot(tangential, tangential);
  if (tangential_squared <= coulomb_limit * coulomb_limit) return false;
  tangential *= coulomb_limit / std::sqrt(tangential_squared);
  return true;
}

// The tangential force on i [N] of the history spring (header paragraph): `displacement` ξ [m] is
// projected, advanced and, when the force is capped at μ |F_n| (`normal_component` [N]), reset.
// Stiffness k_t [N/m], damping η_t [N s/m]; `tangential_velocity` v_t and `normal_speed` v_n [m/s].
inline Vec3 tangential_spring_force(double stiffness, double damping, double friction, double normal_component,
                                    const SpringStepping& stepping, double overlap, const Vec3& normal,
                                    const Vec3& tangential_velocity, double normal_speed, double time_step,
                                    bool is_new_contact, Vec3& displacement) {
  const double spring_step = stepping.spring_step_fraction * time_step;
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
    increment_time = contact_age + stepping.spring_lag * spring_step;
  }
  const double lag_time = stepping.spring_lag * spring_step;
  displacement += increment_time * tangential_velocity;

  // F_t = -k_t (ξ - lag_time v_t) - η_t v_t, with the two velocity terms folded into one.
  Vec3 tangential_force = (-stiffness) * displacement + (stiffness * lag_time - damping) * tangential_velocity;
  if (cap_at_coulomb_limit(tangential_force, friction, normal_component)) {
    displacement = stiffness > 0.0 ? (-1.0 / stiffness) * (tangential_force + damping * tangential_velocity) +
                                         lag_time * tangential_velocity
                                   : Vec3{};
  }
  return tangential_force;
}

// Rolling resistance of the constant directional torque model: on i, T_r = -μ_r R_eff |F_n| ω̂_rel with
// ω_rel = ω_i - ω_j [rad/s] (the partner gets -T_r), |F_n| [N] the normal force's size. Near rest the
// constant torque would reverse the relative rotation within a step and then flip sign every step, so
// its size is capped at I_eff |ω_rel| / (4 h), I_eff = I_i I_j / (I_i + I_j) [kg m²] (I_i for a wall):
// one step then removes at most a quarter of ω_rel, and the capped torque, a linear damping with
// λh = -1/4, lies inside the real stability interval of both integrators (AB3's is (-6/11, 0)).
// Returns zero when ω_rel = 0.
inline Vec3 rolling_resistance_torque(double rolling_friction, double effective_radius, double normal_force,
                                      const Vec3& relative_angular_velocity, double effective_inertia,
                                      double time_step) {
  const double speed = norm(relative_angular_velocity);
  if (!(speed > 0.0)) return Vec3{};
  const double size =
      std::min(rolling_friction * effective_radius * normal_force, 0.25 * effective_inertia * speed / time_step);
  return (-size / speed) * relative_angular_velocity;
}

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
  double normal_damping_factor;  // 2 ζ sqrt(k_n): η_n = factor * sqrt(m_eff) (continuous damping)
  double tangential_damping_ratio;
  bool limit_force;
  double rolling_friction;
  SpringStepping stepping;
  // Calibrated damping: ζ_h(y) for y = ω_0 h up to that of the smallest effective mass, and h sqrt(k_n).
  bool is_calibrated = false;
  DampingTable calibration;
  double time_step_sqrt_stiffness = 0.0;

  explicit LinearSpringDashpot(const ContactParameters& p, const StepScheme& scheme = {})
      : normal_stiffness(p.normal_stiffness),
        tangential_stiffness(p.tangential_stiffness),
        friction(p.friction),
        normal_damping_factor(2.0 * damping_ratio(p.restitution) * std::sqrt(p.normal_stiffness)),
        tangential_damping_ratio(p.tangential_damping_ratio),
        limit_force(p.limit_force),
        rolling_friction(p.rolling_friction) {
    if (p.damping != NormalDamping::calibrated || !(scheme.time_step > 0.0)) return;
    is_calibrated = true;
    time_step_sqrt_stiffness = scheme.time_step * std::sqrt(p.normal_stiffness);
    // 1 % above the largest y of the run, so that rounding never reads past the table.
    const double largest = 1.01 * time_step_sqrt_stiffness / std::sqrt(scheme.smallest_effective_mass);
    calibration = DampingTable(p.restitution, largest, scheme.integrator);
  }

  // η_n [N s/m] of a pair with effective mass m_eff [kg]: 2 ζ sqrt(m_eff k_n), with ζ the continuous
  // ratio or ζ_h(ω_0 h) when calibrated.
  double normal_damping(double effective_mass) const {
    const double root_mass = std::sqrt(effective_mass);
    if (!is_calibrated) return normal_damping_factor * root_mass;
    const double zeta = calibration.at(time_step_sqrt_stiffness / root_mass);
    return 2.0 * zeta * std::sqrt(normal_stiffness) * root_mass;
  }

  PairConstants pair(double effective_mass, double effective_radius) const {
    return {effective_mass, effective_radius, normal_damping(effective_mass)};
  }

  // Returns the force on i [N] and writes the tangential force into `tangential_force` (for the
  // torque, R_i n × F_t). `normal` points from i to its partner; `overlap` [m] > 0; `pair.damping`
  // is η_n of the pair (hoisted out so the pair loop can reuse it); `relative_velocity` [m/s] is v_ij
  // at the contact point; `displacement` [m] is updated in place.
  Vec3 force(double overlap, const Vec3& normal, const Vec3& relative_velocity, const PairConstants& pair,
             double time_step, bool is_new_contact, Vec3& displacement, Vec3& tangential_force) const {
    const double normal_speed = dot(relative_velocity, normal);
    const Vec3 tangential_velocity = relative_velocity - normal_speed * normal;
    const double normal_component = signed_normal_force(overlap, normal_speed, pair.damping);
    tangential_force = tangential_spring_force(tangential_stiffness, tangential_damping(pair), friction,
                                               normal_component, stepping, overlap, normal, tangential_velocity,
                                               normal_speed, time_step, is_new_contact, displacement);
    return normal_component * normal + tangential_force;
  }

  // The dashpot force on i [N] at zero overlap for the current velocities, the jump of a contact
  // event: -η_n v_n n - η_t v_t, the tangential part capped at μ times the normal part. Writes the
  // tangential part into `tangential_jump` (for the torque).
  Vec3 event_jump(const Vec3& normal, const Vec3& relative_velocity, const PairConstants& pair,
                  Vec3& tangential_jump) const {
    const double normal_speed = dot(relative_velocity, normal);
    const double normal_component = signed_normal_force(0.0, normal_speed, pair.damping);
    tangential_jump = (-tangential_damping(pair)) * (relative_velocity - normal_speed * normal);
    cap_at_coulomb_limit(tangential_jump, friction, normal_component);
    return normal_component * normal + tangential_jump;
  }

  // Whether the event correction includes the ramp term (calibrated damping only).
  bool corrects_event_ramp() const { return is_calibrated; }

  // The rate [N/s] at which the repulsive normal force grows at a contact event,
  // s = v_n (k_n - η_n²/m_eff) (v_n > 0 approaching), for the ramp term of the event correction.
  double event_force_rate(const Vec3& normal, const Vec3& relative_velocity, const PairConstants& pair) const {
    return dot(relative_velocity, normal) * (normal_stiffness - pair.damping * pair.damping / pair.effective_mass);
  }

 private:
  // η_t [N s/m]: the ratio times η_n, never negative (the calibrated η_n is slightly negative at e = 1,
  // where it only returns the energy the scheme dissipates in the normal direction).
  double tangential_damping(const PairConstants& pair) const {
    return tangential_damping_ratio * std::max(pair.damping, 0.0);
  }

  // Normal force along n [N] for overlap δ and approach speed v_n; negative is repulsive (pushes i
  // away from its partner). With limit_force an attractive result is clipped to zero.
  double signed_normal_force(double overlap, double normal_speed, double normal_damping) const {
    const double component = -normal_stiffness * overlap - normal_damping * normal_speed;
    return limit_force && component > 0.0 ? 0.0 : component;
  }
};

}  // namespace freeboard::dem
