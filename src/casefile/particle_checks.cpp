// Particle rules of the case file (see particle_checks.hpp).
#include "casefile/particle_checks.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "casefile/toml_text.hpp"
#include "dem/particles.hpp"

namespace freeboard::casefile {

namespace {

// A sum of decimal fractions without the binary noise of its last digits (0.9, not 0.8999999999999999).
double rounded(double sum) { return std::round(sum * 1e12) / 1e12; }

const char* axis_name(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

void check_sources(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  const ParticlesConfig& particles = config.particles;
  std::string given;
  int line = 0;
  if (!particles.initial_bed.empty()) given += "particles.initial_bed", line = values.line("particles", "initial_bed");
  if (!particles.file.empty()) {
    given += std::string(given.empty() ? "" : ", ") + "particles.file";
    line = std::max(line, values.line("particles", "file"));
  }
  if (!particles.list.empty()) given += std::string(given.empty() ? "" : ", ") + "[[particle]] entries";
  if (std::count(given.begin(), given.end(), ',') == 0) return;
  problems.push_back({line, "[particles] " + given, "give the initial bed one way: a saved bed, a file or entries"});
}

// The rules of one [[species]] entry that relate its keys.
void check_one_species(const dem::Species& species, const ResolvedValues& entry, Problems& problems) {
  const int line = entry.header_line;
  const std::string& label = entry.label;
  if (species.count > 0 && species.mass_fraction > 0.0)
    problems.push_back({entry.line("species", "mass_fraction"),
                        label + " count = " + std::to_string(species.count) +
                            ", mass_fraction = " + format_shortest(species.mass_fraction),
                        "give either count or mass_fraction"});
  if (species.count == 0 && !(species.mass_fraction > 0.0))
    problems.push_back({line, label, "needs count > 0 or mass_fraction > 0"});
  if (species.distribution == dem::SizeDistribution::normal ||
      species.distribution == dem::SizeDistribution::log_normal) {
    if (!(species.minimum_diameter < species.diameter && species.diameter < species.maximum_diameter))
      problems.push_back(
          {entry.line("species", "minimum_diameter"),
           label + " minimum_diameter = " + format_shortest(species.minimum_diameter) + ", diameter = " +
               format_shortest(species.diameter) + ", maximum_diameter = " + format_shortest(species.maximum_diameter),
           "must increase, minimum_diameter < diameter < maximum_diameter: the truncation brackets the mean"});
  }
  if (species.distribution == dem::SizeDistribution::table) {
    const double sum = std::accumulate(species.fractions.begin(), species.fractions.end(), 0.0);
    if (species.fractions.size() != species.diameters.size())
      problems.push_back({entry.line("species", "fractions"), label + " fractions",
                          "needs one fraction per diameter: " + std::to_string(species.fractions.size()) +
                              " fractions for " + std::to_string(species.diameters.size()) + " diameters"});
    else if (!(std::fabs(sum - 1.0) <= 1e-6))
      problems.push_back({entry.line("species", "fractions"), label + " fractions",
                          "must sum to 1 within 1e-6; they sum to " + format_shortest(rounded(sum))});
  }
}

void check_species(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  const std::vector<dem::Species>& species = config.particles.species;
  const std::vector<const ResolvedValues*> entries = values.entries_of("species");
  for (std::size_t s = 0; s < species.size(); ++s) check_one_species(species[s], *entries[s], problems);
  const auto by_count =
      std::count_if(species.begin(), species.end(), [](const dem::Species& s) { return s.count > 0; });
  if (by_count > 0 && by_count < std::int64_t(species.size()))
    problems.push_back({entries.front()->header_line, "[[species]] count",
                        "either every species gives its count or every one a mass_fraction; " +
                            std::to_string(by_count) + " of " + std::to_string(species.size()) + " give a count"});
  if (by_count == 0 && !species.empty()) {
    double sum = 0.0;
    for (const dem::Species& s : species) sum += s.mass_fraction;
    if (!(std::fabs(sum - 1.0) <= 1e-6))
      problems.push_back(
          {entries.front()->header_line, "[[species]] mass_fraction",
           "the mass fractions must sum to 1 within 1e-6; they sum to " + format_shortest(rounded(sum))});
  }
}

void check_listed_particles(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  const std::vector<const ResolvedValues*> entries = values.entries_of("particle");
  const std::size_t n_species = std::max<std::size_t>(1, config.particles.species.size());
  for (std::size_t i = 0; i < config.particles.list.size(); ++i) {
    const dem::ListedParticle& particle = config.particles.list[i];
    const ResolvedValues& entry = *entries[i];
    const double radius = 0.5 * particle.diameter;
    std::string outside;
    for (int axis = 0; axis < 3; ++axis) {
      const double x = particle.position[axis], size = config.domain.size[axis];
      if (!(x >= radius && x <= size - radius))
        outside += std::string(outside.empty() ? "" : "; ") + axis_name(axis) + " = " + format_shortest(x) +
                   " m is not in [" + format_shortest(radius) + ", " + format_shortest(size - radius) + "] m";
    }
    if (!outside.empty())
      problems.push_back({entry.line("particle", "position"),
                          entry.label + " position = " + format_toml_vector(particle.position),
                          "the sphere of diameter " + format_shortest(particle.diameter) +
                              " m must lie inside the domain (domain.size = " + format_toml_vector(config.domain.size) +
                              "): " + outside});
    if (particle.species >= n_species)
      problems.push_back({entry.line("particle", "species"),
                          entry.label + " species = " + std::to_string(particle.species),
                          "must be below the number of species, " + std::to_string(n_species)});
  }
}

}  // namespace

bool fills_box(const ParticlesConfig& particles) {
  return particles.initial_bed.empty() && particles.file.empty() && particles.list.empty();
}

ParticleSizes particle_sizes(const ParticlesConfig& particles) {
  ParticleSizes sizes{particles.diameter, particles.diameter, particles.diameter,
                      particles.density,  particles.count,    "particles.diameter"};
  double lightest_mass = dem::sphere_mass(0.5 * particles.diameter, particles.density);
  const auto consider = [&](double smallest, double largest, double density) {
    sizes.largest_diameter = std::max(sizes.largest_diameter, largest);
    sizes.smallest_diameter = std::min(sizes.smallest_diameter, smallest);
    const double mass = dem::sphere_mass(0.5 * smallest, density);
    if (mass < lightest_mass)
      lightest_mass = mass, sizes.lightest_diameter = smallest, sizes.lightest_density = density;
  };
  if (!particles.list.empty()) {
    sizes = {0.0, INFINITY, 0.0, 0.0, 0, "the [[particle]] entries"};
    lightest_mass = INFINITY;
    for (const dem::ListedParticle& p : particles.list) consider(p.diameter, p.diameter, p.density);
  } else if (!particles.species.empty()) {
    sizes = {0.0, INFINITY, 0.0, 0.0, 0, "the [[species]] entries"};
    lightest_mass = INFINITY;
    for (const dem::Species& s : particles.species)
      consider(dem::smallest_diameter(s), dem::largest_diameter(s), s.density);
    const std::vector<std::int64_t> counts = dem::species_counts(particles.species, particles.count);
    sizes.fill_count = std::accumulate(counts.begin(), counts.end(), std::int64_t{0});
  }
  return sizes;
}

void check_particle_entries(const CaseConfig& config, const ResolvedValues& values, Problems& problems) {
  check_sources(config, values, problems);
  check_species(config, values, problems);
  check_listed_particles(config, values, problems);
  const ParticlesConfig& particles = config.particles;
  for (int axis = 0; axis < 3; ++axis) {
    if (particles.freeze_box_min[axis] <= particles.freeze_box_max[axis]) continue;
    problems.push_back(
        {values.line("particles", "freeze_box_min"),
         "[particles] freeze_box_min = " + format_toml_vector(particles.freeze_box_min) +
             ", freeze_box_max = " + format_toml_vector(particles.freeze_box_max),
         std::string("the lower corner must not be above the upper one; it is along ") + axis_name(axis)});
    break;
  }
}

}  // namespace freeboard::casefile
