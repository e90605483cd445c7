// Contact values per species (docs/model.md §3c): a head-on impact of particles of two species with
// their own restitutions rebounds with the pair rule's e_ab = sqrt(e_a e_b), two particles of one
// species with that species' e, and a particle of each species on a wall with its own wall
// restitution, each to 0.1 % (the calibrated damping makes every impact exact to 0.05 % at e >= 0.8
// and 0.13 % at e = 0.5, dem_restitution_step_test.cpp; the values here lie between 0.6 and 0.9).
// A friction set per species follows the pair rule's smaller value. A table of one species whose
// values equal [contact] gives bitwise the trajectory of the single law.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "core/random.hpp"
#include "dem/dem_solver.hpp"
#include "dem/filling.hpp"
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
  dem::Particles p =
      testing::paper_particles({{{0.003 - radius - 0.3e-4, 0.003, 0.003}}, {{0.003 + radius + 0.3e-4, 0.003, 0.003}}});
  p.species[0] = a;
  p.species[1] = b;
  p.velocity[0] = {{0.5, 0.0, 0.0}};
  p.velocity[1] = {{-0.5, 0.0, 0.0}};
  dem::DemSolver solver(settings, std::move(p));
  return testing::run_impact(solver).restitution;
}

// Restitution of a particle of species a falling onto the floor at 1 m/s.
double wall_restitution(const dem::DemSettings& settings, std::uint16_t a) {
  dem::Particles p = testing::paper_particles({{{0.003, radius + 0.3e-4, 0.003}}});
  p.species[0] = a;
  p.velocity[0] = {{0.0, -1.0, 0.0}};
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
