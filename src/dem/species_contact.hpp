// Contact values of one species, and the rule that gives a pair of species its contact values
// (docs/model.md §3c).
//
// A [[species]] entry may set its own restitution e, friction μ, wall restitution and wall friction;
// a value it leaves out is the [contact] one. The pair of species a and b then takes
//   e_ab = sqrt(e_a e_b)        (geometric mean: ln e_ab, which sets the dashpot, is the mean of ln e_a, ln e_b)
//   μ_ab = min(μ_a, μ_b)        (the smoother surface limits the sliding of the pair)
// and a particle of species a on a wall takes the species' own wall values. Two particles of one
// species take that species' values exactly. Every other contact value is the [contact] one.
#pragma once

#include <optional>
#include <vector>

#include "dem/contact_law.hpp"

namespace freeboard::dem {

struct SpeciesContact {
  std::optional<double> restitution;       // e [-] of two particles of the species
  std::optional<double> friction;          // μ [-] of two particles of the species
  std::optional<double> wall_restitution;  // e [-] on a wall
  std::optional<double> wall_friction;     // μ [-] on a wall
  bool sets_any() const { return restitution || friction || wall_restitution || wall_friction; }
  friend bool operator==(const SpeciesContact&, const SpeciesContact&) = default;
};

// The particle-particle contact values of a pair of species, from the [contact] ones.
ContactParameters species_pair_contact(const ContactParameters& contact, const SpeciesContact& a,
                                       const SpeciesContact& b);

// The particle-wall contact values of a species, from the [contact] wall ones.
ContactParameters species_wall_contact(const ContactParameters& wall_contact, const SpeciesContact& a);

// Whether any species sets a contact value of its own (otherwise one law serves every pair).
bool sets_any_contact(const std::vector<SpeciesContact>& species);

}  // namespace freeboard::dem
