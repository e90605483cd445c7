// particles_from_list (see particle_list.hpp).
#include "dem/particle_list.hpp"

namespace freeboard::dem {

Particles particles_from_list(std::span<const ListedParticle> list) {
  Particles particles;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const ListedParticle& entry = list[i];
    const double radius = 0.5 * entry.diameter;
    particles.add(ParticleId(i), entry.species, radius, sphere_mass(radius, entry.density), entry.position);
    particles.velocity[i] = entry.velocity;
    particles.angular_velocity[i] = entry.angular_velocity;
    if (entry.frozen) particles.freeze(i);
  }
  return particles;
}

}  // namespace freeboard::dem
