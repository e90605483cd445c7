// Particle-particle contact times of the linear spring-dashpot, for the case file's time-step rule.
//
// Normal contact duration of two equal spheres (diameter d [m], density rho [kg/m^3], each of mass
// m = rho pi d^3 / 6 [kg], effective mass m_eff = m/2) on a spring k_n [N/m] damped to restitution e:
//     zeta = -ln(e) / sqrt(pi^2 + ln^2 e),   t_n = pi / (sqrt(k_n / m_eff) sqrt(1 - zeta^2))   [s]
// (the half period of the damped oscillator; e.g. Garg et al. 2012, MFiX-DEM documentation, sec. 2).
// Tangential period of the spring k_t [N/m] between rolling solid spheres, whose tangential inertia is
// (2/7) m_eff:
//     t_t = pi sqrt((2/7) m_eff / k_t)   [s]   (infinite for k_t = 0)
// With the Hertz-Mindlin law (src/dem/hertz_mindlin.hpp) the contact time depends on the impact speed
// v = contact.impact_speed: the elastic duration t_n = 2.868 (m_eff² / (R_eff E_eff² v))^(1/5) with
// R_eff = d/4, and t_t = pi sqrt((2/7) m_eff / k_t) with Mindlin's k_t = 8 G_eff sqrt(R_eff δ_max) at the
// largest overlap δ_max of that impact.
// The rule uses the smaller of the two; both come from the DEM contact laws, so that the rule and the
// forces cannot disagree. The largest overlap of the impact (v sqrt(m_eff/k_n) for the linear law)
// is the one overlap_limit is compared with.
#pragma once

#include "dem/contact_law.hpp"

namespace freeboard::casefile {

struct ContactTimes {
  double normal_duration;    // t_n [s]
  double tangential_period;  // t_t [s]
  double limiting;           // min(t_n, t_t) [s], the t_c of the time-step rule
  double largest_overlap;    // of a head-on impact at contact.impact_speed [m]
};

// Contact times of two equal spheres under the particle-particle contact law; diameter and density SI
// as in the header paragraph.
ContactTimes particle_contact_times(const dem::ContactParameters& contact, double diameter, double density);

}  // namespace freeboard::casefile
