// Contact values of one species, and the rule that gives a pair of species its contact values
// (docs/model.md §3c).
//
// A [[species]] entry may set its own restitution e, friction μ, wall restitution and wall friction,
// stiffnesses k_n and k_t (linear law) and Young's modulus E and Poisson ratio ν (Hertz-Mindlin); a
// value it leaves out is the [contact] one. The pair of species a and b then takes
//   e_ab = sqrt(e_a e_b)             (geometric mean: ln e_ab, which sets the dashpot, is the mean of ln e_a, ln e_b)
//   μ_ab = min(μ_a, μ_b)             (the smoother surface limits the sliding of the pair)
//   k_ab = 2 k_a k_b / (k_a + k_b)   (each particle a spring of 2 k in series, so that k_aa = k_a)
//   1/E*_ab = (1 - ν_a²)/E_a + (1 - ν_b²)/E_b,   1/G*_ab = 2 (2 - ν_a)(1 + ν_a)/E_a + 2 (2 - ν_b)(1 + ν_b)/E_b
// (Hertz's and Mindlin's two-material moduli, Johnson 1985, ch. 4 and 7), carried to the law as the one
// material (E, ν) with the same E* and G*. A particle of species a on a wall takes the species' own wall
// e and μ, and meets the wall as a body of the [contact] material: its stiffness or moduli combine with
// the [contact] ones by the same rules. Two particles of one species take that species' values exactly.
// Every other contact value is the [contact] one.
#pragma once

#include <optional>
#include <vector>

#include "dem/contact_law.hpp"

namespace freeboard::dem {

struct SpeciesContact {
  std::optional<double> restitution;           // e [-] of two particles of the species
  std::optional<double> friction;              // μ [-] of two particles of the species
  std::optional<double> wall_restitution;      // e [-] on a wall
  std::optional<double> wall_friction;         // μ [-] on a wall
  std::optional<double> normal_stiffness;      // k_n [N/m] of two particles of the species
  std::optional<double> tangential_stiffness;  // k_t [N/m] of two particles of the species
  std::optional<double> young_modulus;         // E [Pa] of the species' material
  std::optional<double> poisson_ratio;         // ν [-] of the species' material
  bool sets_any() const {
    return restitution || friction || wall_restitution || wall_friction || normal_stiffness || tangential_stiffness ||
           young_modulus || poisson_ratio;
  }
  friend bool operator==(const SpeciesContact&, const SpeciesContact&) = default;
};

// The particle-particle contact values of a pair of species, from the [contact] ones.
ContactParameters species_pair_contact(const ContactParameters& contact, const SpeciesContact& a,
                                       const SpeciesContact& b);

// The particle-wall contact values of a species, from the [contact] wall ones.
ContactParameters species_wall_contact(const ContactParameters& wall_contact, const SpeciesContact& a);

// The contact values of two particles of one species: the [contact] ones with the species' own.
ContactParameters species_own_contact(const ContactParameters& contact, const SpeciesContact& a);

// Whether any species sets a contact value of its own (otherwise one law serves every pair).
bool sets_any_contact(const std::vector<SpeciesContact>& species);

}  // namespace freeboard::dem
