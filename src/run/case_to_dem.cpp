// case_to_dem: the DEM settings gathered from the case's sections, and the initial particle state.
#include "run/case_to_dem.hpp"

#include <algorithm>

#include "dem/filling.hpp"
#include "dem/particle_list.hpp"
#include "io/particle_list_file.hpp"
#include "io/particle_snapshot.hpp"

namespace freeboard::run {

dem::DemSettings dem_settings_from(const casefile::CaseConfig& config) {
  dem::DemSettings settings;
  settings.particle_contact = config.particle_contact;
  settings.wall_contact = config.wall_contact;
  for (const dem::Species& species : config.particles.species) settings.species_contact.push_back(species.contact);
  settings.domain_size = config.domain.size;
  settings.gravity = config.domain.gravity;
  settings.lid = config.domain.lid;
  settings.time_step = config.run.time_step;
  settings.integrator = config.run.integrator;
  settings.neighbour = config.neighbour;
  settings.overlap_limit = config.overlap_limit;
  return settings;
}

namespace {

// The particles of a saved bed, with the case's density where the file has no masses.
dem::Particles saved_bed(const casefile::CaseConfig& config) {
  io::ParticleSnapshot bed = io::read_particle_snapshot(config.particles.initial_bed);
  if (!bed.has_mass)
    for (std::size_t i = 0; i < bed.particles.size(); ++i)
      bed.particles.mass[i] = dem::sphere_mass(bed.particles.radius[i], config.particles.density);
  return std::move(bed.particles);
}

// The box filled with one kind of particle ([particles] count, diameter, density).
dem::Particles filled_bed(const casefile::CaseConfig& config) {
  const double radius = 0.5 * config.particles.diameter;
  const auto centres =
      dem::fill_positions({config.particles.fill_box_min, config.particles.fill_box_max}, config.particles.count,
                          config.particles.diameter, config.particles.fill_jitter, config.particles.fill,
                          std::uint64_t(config.run.seed));
  dem::Particles particles;
  const double mass = dem::sphere_mass(radius, config.particles.density);
  for (std::size_t i = 0; i < centres.size(); ++i) particles.add(dem::ParticleId(i), 0, radius, mass, centres[i]);
  return particles;
}

dem::Particles bed_of(const casefile::CaseConfig& config) {
  const casefile::ParticlesConfig& particles = config.particles;
  if (!particles.initial_bed.empty()) return saved_bed(config);
  if (!particles.file.empty()) {
    const io::ParticleListRules rules{config.domain.size, std::max<std::size_t>(1, particles.species.size()),
                                      particles.density};
    return dem::particles_from_list(io::read_particle_list(particles.file, rules));
  }
  if (!particles.list.empty()) return dem::particles_from_list(particles.list);
  if (!particles.species.empty())
    return dem::fill_species(particles.species, particles.count, {particles.fill_box_min, particles.fill_box_max},
                             particles.fill_jitter, particles.fill, std::uint64_t(config.run.seed));
  return filled_bed(config);
}

}  // namespace

dem::Particles initial_particles(const casefile::CaseConfig& config) {
  dem::Particles particles = bed_of(config);
  // The frozen species and the freeze box hold their particles, whatever the bed's source.
  const casefile::ParticlesConfig& settings = config.particles;
  const bool box_is_empty = settings.freeze_box_min == settings.freeze_box_max;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const bool frozen_species =
        particles.species[i] < settings.species.size() && settings.species[particles.species[i]].frozen;
    bool in_box = true;
    for (int axis = 0; axis < 3; ++axis)
      in_box = in_box && particles.position[i][axis] >= settings.freeze_box_min[axis] &&
               particles.position[i][axis] <= settings.freeze_box_max[axis];
    if (frozen_species || (in_box && !box_is_empty)) particles.freeze(i);
  }
  return particles;
}

}  // namespace freeboard::run
