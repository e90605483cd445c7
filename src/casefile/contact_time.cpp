// Particle-particle contact times of the linear spring-dashpot (see contact_time.hpp).
#include "casefile/contact_time.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace freeboard::casefile {

ContactTimes particle_contact_times(double normal_stiffness, double tangential_stiffness, double restitution,
                                    double diameter, double density) {
  constexpr double pi = std::numbers::pi;
  const double mass = density * pi * diameter * diameter * diameter / 6.0;
  const double effective_mass = mass / 2.0;
  const double log_restitution = std::log(restitution);
  const double damping_ratio = -log_restitution / std::sqrt(pi * pi + log_restitution * log_restitution);
  const double normal_duration =
      pi / (std::sqrt(normal_stiffness / effective_mass) * std::sqrt(1.0 - damping_ratio * damping_ratio));
  const double tangential_period = tangential_stiffness > 0.0
                                       ? pi * std::sqrt((2.0 / 7.0) * effective_mass / tangential_stiffness)
                                       : std::numeric_limits<double>::infinity();
  return {normal_duration, tangential_period, std::min(normal_duration, tangential_period)};
}

}  // namespace freeboard::casefile
