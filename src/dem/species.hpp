// Species: the particle kinds of a filled bed, each with its density and its size distribution.
//
// A species fixes the density ρ [kg/m^3] of its particles and how their diameters d [m] are drawn:
//   fixed       every particle has `diameter`;
//   normal      d ~ N(diameter, standard_deviation²), truncated to [minimum_diameter, maximum_diameter]
//               (redrawn until inside);
//   log-normal  ln d ~ N(μ, σ²) with μ, σ chosen so that the untruncated d has mean `diameter` and
//               standard deviation `standard_deviation`: σ² = ln(1 + s²/m²), μ = ln m - σ²/2; truncated
//               like the normal;
//   table       the listed `diameters` with their number or mass fractions; the counts are the largest-
//               remainder rounding of count × number fraction (a mass fraction w_k becomes the number
//               fraction w_k / d_k³ normalised), so a fill reproduces the table's moments to within one
//               particle per entry.
// The drawn diameters are in species order; the fill shuffles all species together (filling.hpp).
// A species may also set its own restitution and friction (species_contact.hpp); the other contact
// values are those of [contact] for every pair.
#pragma once

#include <cstdint>
#include <vector>

#include "core/random.hpp"
#include "dem/species_contact.hpp"

namespace freeboard::dem {

enum class SizeDistribution { fixed, normal, log_normal, table };
enum class FractionBasis { number, mass };

struct Species {
  double diameter = 1.2e-3;  // d, or the mean of the distribution [m]
  double density = 2600.0;   // [kg/m^3]
  SizeDistribution distribution = SizeDistribution::fixed;
  double standard_deviation = 0.0;  // of d [m] (normal, log-normal)
  double minimum_diameter = 0.0;    // truncation [m] (normal, log-normal)
  double maximum_diameter = 0.0;    // [m]
  std::vector<double> diameters;    // table [m]
  std::vector<double> fractions;    // table: number or mass fractions [-], summing to 1
  FractionBasis fraction_basis = FractionBasis::number;
  std::int64_t count = 0;      // particles of this species; 0 when given by mass_fraction
  double mass_fraction = 0.0;  // share of the bed's mass [-] (with the total particles.count)
  bool frozen = false;         // held fixed (a fixed bed, a target)
  SpeciesContact contact;      // its own contact values; unset ones are those of [contact]
  friend bool operator==(const Species&, const Species&) = default;
};

// The largest diameter the species can produce [m].
double largest_diameter(const Species& species);
// The smallest diameter the species can produce [m].
double smallest_diameter(const Species& species);

// The mean mass of one particle of the species [kg] (the truncated distributions by quadrature).
double mean_particle_mass(const Species& species);

// Particles per species for a bed of `total` particles whose mass fractions are the species'
// mass_fraction (largest-remainder rounding of n_s ∝ w_s / <m_s>), or their own counts when every
// species gives one.
std::vector<std::int64_t> species_counts(const std::vector<Species>& species, std::int64_t total);

// `count` diameters of the species [m], drawn with `random` (fixed and table use no random numbers).
std::vector<double> draw_diameters(const Species& species, std::int64_t count, SplitMix64& random);

}  // namespace freeboard::dem
