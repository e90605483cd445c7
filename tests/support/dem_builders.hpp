// Builders for DEM tests: particles of the reference bed and solver settings in a given box.
#pragma once

#include <vector>

#include "dem/dem_solver.hpp"
#include "dem/particles.hpp"

namespace freeboard::testing {

inline constexpr double paper_diameter = 1.2e-3;  // [m], reference paper Table 1
inline constexpr double paper_density = 2600.0;   // [kg/m^3]

// Particles of the paper's size and density at the given centres, ids 0..n-1, at rest.
inline dem::Particles paper_particles(const std::vector<Vec3>& centres) {
  dem::Particles particles;
  const double radius = 0.5 * paper_diameter;
  for (std::size_t i = 0; i < centres.size(); ++i)
    particles.add(dem::ParticleId(i), 0, radius, dem::sphere_mass(radius, paper_density), centres[i]);
  return particles;
}

// A head-on impact of reference particles: one falling onto the floor at `speed` [m/s] from `gap` [m]
// above it, or two closing along x at `speed` from `gap` apart (each at half the speed), about the
// point (centre, centre, centre) [m].
inline dem::Particles impact_particles(bool with_wall, double speed, double gap, double centre) {
  const double radius = 0.5 * paper_diameter;
  if (with_wall) {
    dem::Particles particles = paper_particles({{{centre, radius + gap, centre}}});
    particles.velocity[0] = {{0.0, -speed, 0.0}};
    return particles;
  }
  dem::Particles particles = paper_particles(
      {{{centre - radius - 0.5 * gap, centre, centre}}, {{centre + radius + 0.5 * gap, centre, centre}}});
  particles.velocity[0] = {{0.5 * speed, 0.0, 0.0}};
  particles.velocity[1] = {{-0.5 * speed, 0.0, 0.0}};
  return particles;
}

// Settings of the reference bed (Table 1) in a box of the given size, gravity off unless asked.
inline dem::DemSettings paper_settings(const Vec3& size, bool with_gravity = false) {
  dem::DemSettings settings;
  settings.domain_size = size;
  settings.gravity = with_gravity ? Vec3{{0.0, -9.81, 0.0}} : Vec3{};
  settings.particle_contact = {1000.0, 500.0, 0.94, 0.3, 0.5, false};
  settings.wall_contact = settings.particle_contact;
  return settings;
}

}  // namespace freeboard::testing
