// case_to_dem: the DEM settings gathered from the case's sections, and the initial particle state.
#include "run/case_to_dem.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>

#include "core/axis.hpp"
#include "core/error.hpp"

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

// "cases/x.toml: particles.initial_bed = 'bed.h5'", the start of a message about the saved bed.
std::string saved_bed_key(const casefile::CaseConfig& config) {
  return config.source_path + ": particles.initial_bed = '" + config.particles.initial_bed + "'";
}

// The lowest and highest extent of the bed's spheres along `axis` [m].
std::pair<double, double> bed_span(const dem::Particles& particles, Axis axis) {
  double low = INFINITY, high = -INFINITY;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    low = std::min(low, particles.position[k][index(axis)] - particles.radius[k]);
    high = std::max(high, particles.position[k][index(axis)] + particles.radius[k]);
  }
  return {low, high};
}

// Every sphere of the saved bed inside the case's domain, up to the overlap the guard allows with a
// wall (contact.overlap_limit of its diameter): a bed of another domain is refused before it starts.
void check_bed_fits_domain(const dem::Particles& particles, const casefile::CaseConfig& config) {
  const Vec3& size = config.domain.size;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double radius = particles.radius[i], allowed = 2.0 * radius * config.overlap_limit;
    for (Axis axis : all_axes) {
      const double x = particles.position[i][index(axis)];
      if (x - radius >= -allowed && x + radius <= size[index(axis)] + allowed) continue;
      const auto [low, high] = bed_span(particles, axis);
      std::ostringstream message;
      message << saved_bed_key(config) << ": particle " << particles.id[i] << " (" << name(axis) << " = " << x
              << " m, radius " << radius << " m) lies outside domain.size = [" << size[0] << ", " << size[1] << ", "
              << size[2] << "] m along " << name(axis) << "; the bed spans " << name(axis) << " from " << low << " to "
              << high << " m: a bed of another domain?";
      throw CaseError(message.str());
    }
  }
}

// The particles of a saved bed, with the case's density where the file has no masses.
dem::Particles saved_bed(const casefile::CaseConfig& config) {
  FREEBOARD_CHECK(std::filesystem::exists(config.particles.initial_bed), CaseError,
                  saved_bed_key(config) << ": no such file (the final.h5 or a snapshot of the run that makes the "
                                           "bed: run that case first)");
  io::ParticleSnapshot bed = io::read_particle_snapshot(config.particles.initial_bed);
  check_bed_fits_domain(bed.particles, config);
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
