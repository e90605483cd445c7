// Particle-particle contact times for the time-step rule, from the DEM contact law itself (dem/contact_law.hpp)
// so that the rule and the forces cannot disagree.
#include "casefile/contact_time.hpp"

#include <algorithm>
#include <cmath>

#include "dem/hertz_mindlin.hpp"
#include "dem/particles.hpp"

namespace freeboard::casefile {

ContactTimes particle_contact_times(const dem::ContactParameters& contact, double diameter, double density) {
  const double effective_mass = 0.5 * dem::sphere_mass(0.5 * diameter, density);
  const double speed = contact.impact_speed;
  if (contact.law == dem::ContactLawKind::hertz_mindlin) {
    const double effective_radius = 0.25 * diameter;
    const double normal_duration = dem::hertz_contact_duration(contact, effective_mass, effective_radius, speed);
    const double tangential_period =
        dem::hertz_tangential_half_period(contact, effective_mass, effective_radius, speed);
    return {normal_duration, tangential_period, std::min(normal_duration, tangential_period),
            dem::hertz_largest_overlap(contact, effective_mass, effective_radius, speed)};
  }
  const double normal_duration = dem::contact_duration(contact, effective_mass);
  const double tangential_period = dem::tangential_half_period(contact, effective_mass);
  return {normal_duration, tangential_period, std::min(normal_duration, tangential_period),
          speed * std::sqrt(effective_mass / contact.normal_stiffness)};
}

}  // namespace freeboard::casefile
