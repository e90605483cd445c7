// Particle rules of the case file: where the initial bed comes from, the [[species]] entries and the
// [[particle]] entries, and the sizes the other rules need from them.
//
// 1. At most one source besides the fill: particles.initial_bed, particles.file or [[particle]] entries.
// 2. [[species]]: every entry gives its count, or every entry a mass_fraction (the fractions summing to
//    1 within 1e-6), not both in one entry; a truncated distribution has minimum_diameter < diameter <
//    maximum_diameter; a table has as many fractions as diameters, summing to 1 within 1e-6.
// 3. [[particle]]: the sphere inside the domain (r <= x_a <= L_a - r along every axis), its species
//    among the [[species]] entries (0 when there are none).
// 4. The freeze box: min <= max along every axis.
// A particles.file is checked row by row when it is read (io/particle_list_file.hpp), by `check` too.
#pragma once

#include "casefile/case_config.hpp"
#include "casefile/problems.hpp"
#include "casefile/resolved_values.hpp"

namespace freeboard::casefile {

// Whether the case fills a box (no saved bed, particle file or [[particle]] entries).
bool fills_box(const ParticlesConfig& particles);

// The particle diameters and densities the other rules use, with the keys they come from.
struct ParticleSizes {
  double largest_diameter;   // of the fill: its lattice spacing [m]
  double smallest_diameter;  // for the neighbour skin [m]
  double lightest_diameter;  // the diameter and density of the lightest particle (the contact time)
  double lightest_density;
  std::int64_t fill_count;  // particles the fill places
  const char* source;       // "particles.diameter", "the [[species]] entries", "the [[particle]] entries"
};
ParticleSizes particle_sizes(const ParticlesConfig& particles);

// Appends a problem for every broken rule above.
void check_particle_entries(const CaseConfig& config, const ResolvedValues& values, Problems& problems);

}  // namespace freeboard::casefile
