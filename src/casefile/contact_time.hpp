// Particle-particle contact times of the linear spring-dashpot, for the case file's time-step rule.
//
// Normal contact duration of two equal spheres (diameter d [m], density rho [kg/m^3], each of mass
// m = rho pi d^3 / 6 [kg], effective mass m_eff = m/2) on a spring k_n [N/m] damped to restitution e:
//     zeta = -ln(e) / sqrt(pi^2 + ln^2 e),   t_n = pi / (sqrt(k_n / m_eff) sqrt(1 - zeta^2))   [s]
// (the half period of the damped oscillator; e.g. Garg et al. 2012, MFiX-DEM documentation, sec. 2).
// Tangential period of the spring k_t [N/m] between rolling solid spheres, whose tangential inertia is
// (2/7) m_eff:
//     t_t = pi sqrt((2/7) m_eff / k_t)   [s]   (infinite for k_t = 0)
// The rule uses the smaller of the two; both come from the DEM contact law (src/dem/contact_law.hpp).
#pragma once

#include "dem/contact_law.hpp"

namespace freeboard::casefile {

struct ContactTimes {
  double normal_duration;    // t_n [s]
  double tangential_period;  // t_t [s]
  double limiting;           // min(t_n, t_t) [s], the t_c of the time-step rule
};

// Contact times of two equal spheres under the particle-particle contact law; diameter and density SI
// as in the header paragraph.
ContactTimes particle_contact_times(const dem::ContactParameters& contact, double diameter, double density);

}  // namespace freeboard::casefile
