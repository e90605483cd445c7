// The pair rule of species_contact.hpp.
#include "dem/species_contact.hpp"

#include <algorithm>
#include <cmath>

namespace freeboard::dem {

namespace {

// The geometric mean; the value itself for equal values, so that one species keeps its own e exactly.
double geometric_mean(double a, double b) { return a == b ? a : std::sqrt(a * b); }

}  // namespace

ContactParameters species_pair_contact(const ContactParameters& contact, const SpeciesContact& a,
                                       const SpeciesContact& b) {
  ContactParameters pair = contact;
  pair.restitution =
      geometric_mean(a.restitution.value_or(contact.restitution), b.restitution.value_or(contact.restitution));
  pair.friction = std::min(a.friction.value_or(contact.friction), b.friction.value_or(contact.friction));
  return pair;
}

ContactParameters species_wall_contact(const ContactParameters& wall_contact, const SpeciesContact& a) {
  ContactParameters wall = wall_contact;
  wall.restitution = a.wall_restitution.value_or(wall_contact.restitution);
  wall.friction = a.wall_friction.value_or(wall_contact.friction);
  return wall;
}

bool sets_any_contact(const std::vector<SpeciesContact>& species) {
  return std::any_of(species.begin(), species.end(), [](const SpeciesContact& s) { return s.sets_any(); });
}

}  // namespace freeboard::dem
