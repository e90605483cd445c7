// Contact values per species (docs/model.md §3c): a head-on impact of particles of two species with
// their own restitutions rebounds with the pair rule's e_ab = sqrt(e_a e_b), two particles of one
// species with that species' e, and a particle of each species on a wall with its own wall
// restitution, each to 0.1 % (the calibrated damping makes every impact exact to 0.05 % at e >= 0.7
// and 0.15 % at e = 0.5, dem_restitution_step_test.cpp; the values here lie between 0.6 and 0.9).
// A friction set per species follows the pair rule's smaller value. A table of one species whose
// values equal [contact] gives bitwise the trajectory of the single law.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "core/random.hpp"
#include "dem/dem_solver.hpp"
#include "dem/filling.hpp"
#include "dem/hertz_mindlin.hpp"
#include "support/approx.hpp"
#include "support/dem_builders.hpp"
#include "support/dem_impacts.hpp"

using namespace freeboard;
using freeboard::testing::approx;

namespace {

constexpr double radius = 0.5 * testing::paper_diameter;
const Vec3 box{{0.006, 0.008, 0.006}};

// Two species with restitutions 0.9 and 0.6 and wall restitutions 0.85 and 0.7; [contact] keeps 0.94.
dem::DemSettings two_species_settings() {
  dem::DemSettings settings = testing::paper_settings(box);
  settings.species_contact.resize(2);
  settings.species_contact[0].restitution = 0.9;
  settings.species_contact[1].restitution = 0.6;
  settings.species_contact[0].wall_restitution = 0.85;
  settings.species_contact[1].wall_restitution = 0.7;
  return settings;
}

// Restitution of a head-on pair of species a and b closing at 1 m/s.
double pair_restitution(const dem::DemSettings& settings, std::uint16_t a, std::uint16_t b) {
  dem::Particles p = testing::impact_particles(false, 1.0, 0.6e-4, 0.003);
  p.species[0] = a;
  p.species[1] = b;
  dem::DemSolver solver(settings, std::move(p));
  return testing::run_impact(solver).restitution;
}

// Restitution of a particle of species a falling onto the floor at 1 m/s.
double wall_restitution(const dem::DemSettings& settings, std::uint16_t a) {
  dem::Particles p = testing::impact_particles(true, 1.0, 0.3e-4, 0.003);
  p.species[0] = a;
  dem::DemSolver solver(settings, std::move(p));
  return testing::run_impact(solver).restitution;
}

}  // namespace

TEST_CASE("two species: a pair rebounds with sqrt(e_a e_b), one species with its own e",
          "[verification][dem][impact][species]") {
  const testing::SingleThread single_thread;
  const dem::DemSettings settings = two_species_settings();
  CHECK(pair_restitution(settings, 0, 1) == approx(std::sqrt(0.9 * 0.6), 0.0, 1e-3));
  CHECK(pair_restitution(settings, 1, 0) == approx(std::sqrt(0.9 * 0.6), 0.0, 1e-3));
  CHECK(pair_restitution(settings, 0, 0) == approx(0.9, 0.0, 1e-3));
  CHECK(pair_restitution(settings, 1, 1) == approx(0.6, 0.0, 1e-3));
}

TEST_CASE("two species: each rebounds from a wall with its own wall restitution",
          "[verification][dem][impact][species]") {
  const testing::SingleThread single_thread;
  const dem::DemSettings settings = two_species_settings();
  CHECK(wall_restitution(settings, 0) == approx(0.85, 0.0, 1e-3));
  CHECK(wall_restitution(settings, 1) == approx(0.7, 0.0, 1e-3));
}

TEST_CASE("the pair rule: geometric mean of e, smaller μ, own values for one species", "[verification][dem][species]") {
  dem::ContactParameters contact;
  contact.restitution = 0.94;
  contact.friction = 0.3;
  dem::SpeciesContact a, b, unset;
  a.restitution = 0.8;
  a.friction = 0.5;
  b.restitution = 0.5;
  b.friction = 0.1;
  b.wall_friction = 0.2;
  CHECK(dem::species_pair_contact(contact, a, b).restitution == approx(std::sqrt(0.4), 0.0, 1e-15));
  CHECK(dem::species_pair_contact(contact, a, b).friction == 0.1);
  CHECK(dem::species_pair_contact(contact, a, a).restitution == 0.8);
  CHECK(dem::species_pair_contact(contact, a, unset).restitution == approx(std::sqrt(0.8 * 0.94), 0.0, 1e-15));
  CHECK(dem::species_pair_contact(contact, a, unset).friction == 0.3);
  CHECK(dem::species_wall_contact(contact, b).friction == 0.2);
  CHECK(dem::species_wall_contact(contact, b).restitution == 0.94);
  CHECK(dem::species_pair_contact(contact, unset, unset) == contact);
  CHECK(dem::species_wall_contact(contact, unset) == contact);
}

TEST_CASE("the pair rule: springs in series, Hertz's two-material moduli, own values for one species",
          "[verification][dem][species]") {
  dem::ContactParameters contact;  // k_n = 1000 N/m, k_t = 500 N/m, E = 1e7 Pa, ν = 0.25
  dem::SpeciesContact a, b;
  a.normal_stiffness = 4000.0;
  b.tangential_stiffness = 0.0;
  b.young_modulus = 4e7;
  b.poisson_ratio = 0.3;
  const dem::ContactParameters pair = dem::species_pair_contact(contact, a, b);
  CHECK(pair.normal_stiffness == approx(2.0 * 4000.0 * 1000.0 / 5000.0, 0.0, 1e-15));
  CHECK(pair.tangential_stiffness == 0.0);  // in series with no spring, no spring
  CHECK(dem::species_pair_contact(contact, a, a).normal_stiffness == 4000.0);
  CHECK(dem::species_pair_contact(contact, b, b).young_modulus == 4e7);
  CHECK(dem::species_pair_contact(contact, b, b).poisson_ratio == 0.3);
  // The law's moduli of the equivalent material are Hertz's and Mindlin's for the two materials
  // (Johnson 1985): 1/E* = Σ (1 - ν²)/E, 1/G* = Σ 2 (2 - ν)(1 + ν)/E, to round-off.
  const double normal_compliance = (1.0 - 0.25 * 0.25) / 1e7 + (1.0 - 0.3 * 0.3) / 4e7;
  const double shear_compliance = 2.0 * (2.0 - 0.25) * 1.25 / 1e7 + 2.0 * (2.0 - 0.3) * 1.3 / 4e7;
  CHECK(dem::effective_young_modulus(pair) == approx(1.0 / normal_compliance, 0.0, 1e-13));
  CHECK(dem::effective_shear_modulus(pair) == approx(1.0 / shear_compliance, 0.0, 1e-13));
  // A species on a wall meets a body of the [contact] material.
  const dem::ContactParameters wall = dem::species_wall_contact(contact, b);
  CHECK(dem::effective_young_modulus(wall) == approx(1.0 / normal_compliance, 0.0, 1e-13));
  CHECK(dem::species_wall_contact(contact, a).normal_stiffness == approx(1600.0, 0.0, 1e-15));
}

TEST_CASE("a species table with the [contact] values gives the single law's trajectory bitwise",
          "[verification][dem][species][determinism]") {
  const testing::SingleThread single_thread;
  const Vec3 size{{0.02, 0.02, 0.0096}};
  dem::DemSettings settings = testing::paper_settings(size, true);
  auto centres = dem::fill_positions({Vec3{}, size}, 800, testing::paper_diameter, 0.1, dem::FillPattern::lattice, 3);
  dem::Particles particles = testing::paper_particles(centres);
  SplitMix64 random(5);
  for (auto& v : particles.velocity)
    for (int a = 0; a < 3; ++a) v[a] = random.uniform(-1.0, 1.0);
  const auto run = [&](const dem::DemSettings& of_run) {
    dem::DemSolver solver(of_run, particles);
    for (int step = 0; step < 300; ++step) solver.step();
    return solver.particles().position;
  };
  dem::DemSettings per_species = settings;
  per_species.species_contact.resize(1);
  per_species.species_contact[0].restitution = settings.particle_contact.restitution;
  per_species.species_contact[0].wall_friction = settings.wall_contact.friction;
  const std::vector<Vec3> single = run(settings), table = run(per_species);
  REQUIRE(single.size() == table.size());
  CHECK(std::memcmp(single.data(), table.data(), single.size() * sizeof(Vec3)) == 0);
}

namespace {

// Two species: [contact] (species 0) and species 1 four times as stiff (linear law) or of E = 4e7 Pa,
// ν = 0.3 against [contact]'s 1e7 Pa, 0.25 (Hertz-Mindlin), elastic, at the jet runs' step.
dem::DemSettings elastic_two_species_settings(dem::ContactLawKind law) {
  dem::DemSettings settings = testing::paper_settings(box);
  settings.time_step = 5e-6;
  for (dem::ContactParameters* contact : {&settings.particle_contact, &settings.wall_contact}) {
    contact->law = law;
    contact->restitution = 1.0;
  }
  settings.species_contact.resize(2);
  settings.species_contact[1].normal_stiffness = 4000.0;
  settings.species_contact[1].young_modulus = 4e7;
  settings.species_contact[1].poisson_ratio = 0.3;
  return settings;
}

testing::ImpactResult species_impact(const dem::DemSettings& settings, bool with_wall) {
  dem::Particles p = testing::impact_particles(with_wall, 1.0, 0.3e-4, 0.003);
  p.species.back() = 1;
  dem::DemSolver solver(settings, std::move(p));
  return testing::run_impact(solver);
}

}  // namespace

TEST_CASE("two species of different stiffness: an impact lasts the contact of the combined spring",
          "[verification][dem][impact][species]") {
  const testing::SingleThread single_thread;
  const double mass = dem::sphere_mass(radius, testing::paper_density);
  const dem::DemSettings settings = elastic_two_species_settings(dem::ContactLawKind::linear_spring_dashpot);
  for (bool with_wall : {true, false}) {
    // Pair: k_ab = 2 (1000)(4000)/5000 = 1600 N/m; wall (of the [contact] spring): also 1600 N/m.
    dem::ContactParameters combined = settings.particle_contact;
    combined.normal_stiffness = 1600.0;
    const double expected = dem::contact_duration(combined, with_wall ? mass : 0.5 * mass);
    const testing::ImpactResult result = species_impact(settings, with_wall);
    CAPTURE(with_wall, result.duration, expected, result.restitution);
    // 0.5 %: crossings interpolated at ~17 steps per contact; [contact]'s 1000 N/m or the stiff
    // species' 4000 N/m alone would be 26 % or 37 % off.
    CHECK(result.duration == approx(expected, 0.0, 5e-3));
    // The calibrated elastic contact of the combined spring (y = ω_0 h = 0.18 for the pair), to the
    // 0.05 % of docs/model.md §3a (measured: 0.002 %).
    CHECK(result.restitution == approx(1.0, 0.0, 5e-4));
  }
}

TEST_CASE("two species of different materials: a Hertz impact lasts the two-material Hertz contact",
          "[verification][dem][impact][species][hertz]") {
  const testing::SingleThread single_thread;
  const double mass = dem::sphere_mass(radius, testing::paper_density);
  const dem::DemSettings settings = elastic_two_species_settings(dem::ContactLawKind::hertz_mindlin);
  // 1/E* = (1 - 0.25²)/1e7 + (1 - 0.3²)/4e7, for the pair and for species 1 on a wall of [contact]'s material.
  const double effective_modulus = 1.0 / ((1.0 - 0.25 * 0.25) / 1e7 + (1.0 - 0.3 * 0.3) / 4e7);
  for (bool with_wall : {true, false}) {
    const double effective_mass = with_wall ? mass : 0.5 * mass;
    const double effective_radius = with_wall ? radius : 0.5 * radius;
    const double expected = 2.868 * std::pow(effective_mass * effective_mass /
                                                 (effective_radius * effective_modulus * effective_modulus * 1.0),
                                             0.2);
    const testing::ImpactResult result = species_impact(settings, with_wall);
    CAPTURE(with_wall, result.duration, expected, result.restitution);
    // 0.5 %, as for one material (dem_hertz_impact_test.cpp; the closed form's constant has four digits);
    // the species' own E* alone would be 31 % shorter, [contact]'s 21 % longer.
    CHECK(result.duration == approx(expected, 0.0, 5e-3));
  }
}
