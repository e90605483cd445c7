// The pair rule of species_contact.hpp.
#include "dem/species_contact.hpp"

#include <algorithm>
#include <cmath>

namespace freeboard::dem {

namespace {

// The geometric mean; the value itself for equal values, so that one species keeps its own e exactly.
double geometric_mean(double a, double b) { return a == b ? a : std::sqrt(a * b); }

// Two springs of 2a and 2b in series; the value itself for equal values, and 0 when either is 0.
double series_stiffness(double a, double b) { return a == b ? a : a + b > 0.0 ? 2.0 * a * b / (a + b) : 0.0; }

// Young's modulus and Poisson ratio of one body.
struct Material {
  double young_modulus;
  double poisson_ratio;
};

// The one material whose contact with itself has the effective moduli of a contact between a and b:
// with r = G*/E* (which lies between the r of a and of b, a mediant of theirs), E*/G* of one material
// (1 - ν)/(2 (2 - ν)) = r gives ν = (1 - 4 r)/(1 - 2 r), and then E = 2 (1 - ν²) E*.
Material equivalent_material(const Material& a, const Material& b) {
  if (a.young_modulus == b.young_modulus && a.poisson_ratio == b.poisson_ratio) return a;
  const auto normal_compliance = [](const Material& m) {
    return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.young_modulus;
  };
  const auto shear_compliance = [](const Material& m) {
    return 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.young_modulus;
  };
  const double effective_modulus = 1.0 / (normal_compliance(a) + normal_compliance(b));
  const double effective_shear = 1.0 / (shear_compliance(a) + shear_compliance(b));
  const double ratio = effective_shear / effective_modulus;
  const double poisson_ratio = (1.0 - 4.0 * ratio) / (1.0 - 2.0 * ratio);
  return {2.0 * (1.0 - poisson_ratio * poisson_ratio) * effective_modulus, poisson_ratio};
}

// `base` with the elastic values of the contact between a body of `a` values and one of `b` values.
ContactParameters with_elastic_pair(ContactParameters base, const ContactParameters& a, const ContactParameters& b) {
  base.normal_stiffness = series_stiffness(a.normal_stiffness, b.normal_stiffness);
  base.tangential_stiffness = series_stiffness(a.tangential_stiffness, b.tangential_stiffness);
  const Material material = equivalent_material({a.young_modulus, a.poisson_ratio}, {b.young_modulus, b.poisson_ratio});
  base.young_modulus = material.young_modulus;
  base.poisson_ratio = material.poisson_ratio;
  return base;
}

}  // namespace

ContactParameters species_own_contact(const ContactParameters& contact, const SpeciesContact& a) {
  ContactParameters own = contact;
  own.restitution = a.restitution.value_or(contact.restitution);
  own.friction = a.friction.value_or(contact.friction);
  own.normal_stiffness = a.normal_stiffness.value_or(contact.normal_stiffness);
  own.tangential_stiffness = a.tangential_stiffness.value_or(contact.tangential_stiffness);
  own.young_modulus = a.young_modulus.value_or(contact.young_modulus);
  own.poisson_ratio = a.poisson_ratio.value_or(contact.poisson_ratio);
  return own;
}

ContactParameters species_pair_contact(const ContactParameters& contact, const SpeciesContact& a,
                                       const SpeciesContact& b) {
  const ContactParameters own_a = species_own_contact(contact, a), own_b = species_own_contact(contact, b);
  ContactParameters pair = with_elastic_pair(contact, own_a, own_b);
  pair.restitution = geometric_mean(own_a.restitution, own_b.restitution);
  pair.friction = std::min(own_a.friction, own_b.friction);
  return pair;
}

ContactParameters species_wall_contact(const ContactParameters& wall_contact, const SpeciesContact& a) {
  ContactParameters wall = with_elastic_pair(wall_contact, species_own_contact(wall_contact, a), wall_contact);
  wall.restitution = a.wall_restitution.value_or(wall_contact.restitution);
  wall.friction = a.wall_friction.value_or(wall_contact.friction);
  return wall;
}

bool sets_any_contact(const std::vector<SpeciesContact>& species) {
  return std::any_of(species.begin(), species.end(), [](const SpeciesContact& s) { return s.sets_any(); });
}

}  // namespace freeboard::dem
