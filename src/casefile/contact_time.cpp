// Particle-particle contact times for the time-step rule, from the DEM contact law itself (dem/contact_law.hpp)
// so that the rule and the forces cannot disagree.
#include "casefile/contact_time.hpp"

#include <algorithm>

#include "dem/contact_law.hpp"
#include "dem/particles.hpp"

namespace freeboard::casefile {

ContactTimes particle_contact_times(double normal_stiffness, double tangential_stiffness, double restitution,
                                    double diameter, double density) {
  dem::ContactParameters parameters;
  parameters.normal_stiffness = normal_stiffness;
  parameters.tangential_stiffness = tangential_stiffness;
  parameters.restitution = restitution;
  const double effective_mass = 0.5 * dem::sphere_mass(0.5 * diameter, density);
  const double normal_duration = dem::contact_duration(parameters, effective_mass);
  const double tangential_period = dem::tangential_half_period(parameters, effective_mass);
  return {normal_duration, tangential_period, std::min(normal_duration, tangential_period)};
}

}  // namespace freeboard::casefile
