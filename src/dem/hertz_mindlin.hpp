// Hertz-Mindlin contact with Coulomb friction: the nonlinear alternative to the linear spring-dashpot
// (docs/model.md §3b).
//
// Both partners of one material (Young's modulus E [Pa], Poisson ratio ν); walls are of the same
// material. For overlap δ, effective radius R_eff = R_i R_j/(R_i + R_j) (R_i for a wall) and
// effective mass m_eff, with a = sqrt(R_eff δ):
//   E_eff = E / (2 (1 - ν²)),  G_eff = E / (4 (2 - ν)(1 + ν)),
//   F_n = -(4/3) E_eff a δ n - γ_n v_n,   γ_n = -2 sqrt(5/6) β sqrt(S_n m_eff),  S_n = 2 E_eff a,
//   β = ln e / sqrt(ln² e + π²),
// the damping of the LIGGGHTS hertz model (Tsuji et al. 1992's δ^(1/4) form). Tangential: Mindlin's
// no-slip stiffness k_t = S_t = 8 G_eff a on the history spring of contact_law.hpp,
//   F_t = -k_t ξ - γ_t v_t,  γ_t = -2 sqrt(5/6) β sqrt(S_t m_eff),  capped at μ |F_n|.
// With this coefficient (that of LIGGGHTS's hertz model) the restitution does not depend on the
// impact speed, and a converged integration of the nondimensional impact returns the set e to within 1e-7 for e in
// [0.05, 0.94]; the linear law's 2β without √(5/6) would give 0.9345 for e = 0.94 and 0.4663 for
// e = 0.5 (docs/model.md §3b). The DEM integrators reach it to their own error at the run's step;
// the damping is not calibrated to them. Both forces vanish at zero overlap, so a contact event needs
// no correction.
// Elastic contact duration at impact speed v (Hertz):
//   t_c = 2 δ_max / v ∫_0^1 (1 - u^(5/2))^(-1/2) du ≈ 2.868 (m_eff² / (R_eff E_eff² v))^(1/5),
//   δ_max = (15 m_eff v² / (16 E_eff sqrt(R_eff)))^(2/5).
#pragma once

#include <cmath>

#include "dem/contact_law.hpp"

namespace freeboard::dem {

inline double effective_young_modulus(const ContactParameters& p) {
  return p.young_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
}
inline double effective_shear_modulus(const ContactParameters& p) {
  return p.young_modulus / (4.0 * (2.0 - p.poisson_ratio) * (1.0 + p.poisson_ratio));
}

// δ_max [m] of an elastic Hertz impact at normal speed v [m/s].
inline double hertz_largest_overlap(const ContactParameters& p, double effective_mass, double effective_radius,
                                    double speed) {
  const double stiffness_factor = 16.0 * effective_young_modulus(p) * std::sqrt(effective_radius);
  return std::pow(15.0 * effective_mass * speed * speed / stiffness_factor, 0.4);
}

// Elastic Hertz contact duration t_c [s] at normal impact speed v [m/s] (header paragraph); the integral
// is (2/5) B(2/5, 1/2).
inline double hertz_contact_duration(const ContactParameters& p, double effective_mass, double effective_radius,
                                     double speed) {
  const double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 2.0 * hertz_largest_overlap(p, effective_mass, effective_radius, speed) / speed * integral;
}

// Half period [s] of the sticking tangential oscillation at the largest overlap of an impact at speed
// v [m/s], k_t = 8 G_eff sqrt(R_eff δ_max) on the tangential inertia (2/7) m_eff.
inline double hertz_tangential_half_period(const ContactParameters& p, double effective_mass, double effective_radius,
                                           double speed) {
  const double overlap = hertz_largest_overlap(p, effective_mass, effective_radius, speed);
  const double stiffness = 8.0 * effective_shear_modulus(p) * std::sqrt(effective_radius * overlap);
  return M_PI * std::sqrt(2.0 / 7.0 * effective_mass / stiffness);
}

// The force on particle i of one Hertz-Mindlin contact (the interface of LinearSpringDashpot).
struct HertzMindlin {
  double effective_modulus;         // E_eff [Pa]
  double shear_modulus;             // G_eff [Pa]
  double damping_coefficient;       // -2 sqrt(5/6) β >= 0
  double tangential_damping_ratio;  // γ_t / γ_n = sqrt(S_t / S_n) = sqrt(4 G_eff / E_eff)
  double friction;
  bool limit_force;
  double rolling_friction;
  SpringStepping stepping;

  explicit HertzMindlin(const ContactParameters& p)
      : effective_modulus(effective_young_modulus(p)),
        shear_modulus(effective_shear_modulus(p)),
        damping_coefficient(2.0 * std::sqrt(5.0 / 6.0) * std::fabs(std::log(p.restitution)) /
                            std::sqrt(std::log(p.restitution) * std::log(p.restitution) + M_PI * M_PI)),
        tangential_damping_ratio(std::sqrt(4.0 * effective_shear_modulus(p) / effective_young_modulus(p))),
        friction(p.friction),
        limit_force(p.limit_force),
        rolling_friction(p.rolling_friction) {}

  // `damping` is γ_n / sqrt(a): -2 sqrt(5/6) β sqrt(2 E_eff m_eff).
  PairConstants pair(double effective_mass, double effective_radius) const {
    return {effective_mass, effective_radius,
            damping_coefficient * std::sqrt(2.0 * effective_modulus * effective_mass)};
  }

  Vec3 force(double overlap, const Vec3& normal, const Vec3& relative_velocity, const PairConstants& pair,
             double time_step, bool is_new_contact, Vec3& displacement, Vec3& tangential_force) const {
    const double normal_speed = dot(relative_velocity, normal);
    const Vec3 tangential_velocity = relative_velocity - normal_speed * normal;
    const double contact_radius = std::sqrt(pair.effective_radius * overlap);  // a
    const double normal_damping = pair.damping * std::sqrt(contact_radius);    // γ_n
    double normal_component =
        -(4.0 / 3.0) * effective_modulus * contact_radius * overlap - normal_damping * normal_speed;
    if (limit_force && normal_component > 0.0) normal_component = 0.0;
    tangential_force =
        tangential_spring_force(8.0 * shear_modulus * contact_radius, tangential_damping_ratio * normal_damping,
                                friction, normal_component, stepping, overlap, normal, tangential_velocity,
                                normal_speed, time_step, is_new_contact, displacement);
    return normal_component * normal + tangential_force;
  }

  // Both forces vanish at zero overlap: a contact event has no jump and no ramp to correct.
  Vec3 event_jump(const Vec3&, const Vec3&, const PairConstants&, Vec3& tangential_jump) const {
    tangential_jump = Vec3{};
    return Vec3{};
  }
  bool corrects_event_ramp() const { return false; }
  double event_force_rate(const Vec3&, const Vec3&, const PairConstants&) const { return 0.0; }
};

}  // namespace freeboard::dem
