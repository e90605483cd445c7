// case_to_dem: the DEM settings gathered from the case's sections, and the initial particle state.
#include "run/case_to_dem.hpp"

#include "dem/filling.hpp"
#include "io/particle_snapshot.hpp"

namespace freeboard::run {

dem::DemSettings dem_settings_from(const casefile::CaseConfig& config) {
  dem::DemSettings settings;
  settings.particle_contact = config.particle_contact;
  settings.wall_contact = config.wall_contact;
  settings.domain_size = config.domain.size;
  settings.gravity = config.domain.gravity;
  settings.lid = config.domain.lid;
  settings.time_step = config.run.time_step;
  settings.integrator = config.run.integrator;
  settings.neighbour = config.neighbour;
  settings.overlap_limit = config.overlap_limit;
  return settings;
}

dem::Particles initial_particles(const casefile::CaseConfig& config) {
  const double radius = 0.5 * config.particles.diameter;
  if (!config.particles.initial_bed.empty()) {
    io::ParticleSnapshot bed = io::read_particle_snapshot(config.particles.initial_bed);
    for (std::size_t i = 0; i < bed.particles.size(); ++i)
      bed.particles.mass[i] = dem::sphere_mass(bed.particles.radius[i], config.particles.density);
    return std::move(bed.particles);
  }
  const auto centres =
      dem::fill_positions({config.particles.fill_box_min, config.particles.fill_box_max}, config.particles.count,
                          config.particles.diameter, config.particles.fill_jitter, config.particles.fill,
                          std::uint64_t(config.run.seed));
  dem::Particles particles;
  const double mass = dem::sphere_mass(radius, config.particles.density);
  for (std::size_t i = 0; i < centres.size(); ++i) particles.add(dem::ParticleId(i), 0, radius, mass, centres[i]);
  return particles;
}

}  // namespace freeboard::run
