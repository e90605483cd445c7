// Skipping near misses by the travel bound (neighbour_list.hpp) changes nothing but the work: on
// particles that drift into and out of contact, through rebuilds, the forces, torques and contact
// flags of a list that skips are bitwise those of a list that tests every entry, while most tests of
// near misses are skipped. A bound reported too small (a quarter of the true moves) misses contacts, so
// the comparison can fail.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/random.hpp"
#include "dem/contact_forces.hpp"
#include "dem/neighbour_list.hpp"
#include "support/dem_builders.hpp"

using namespace freeboard;

namespace {

// One particle system with its own list, stepped by the same drift as the others.
struct Copy {
  dem::Particles particles;
  dem::NeighbourList list;
  double travel_factor;  // the share of the true largest move that is reported to the list
};

}  // namespace

TEST_CASE("skipping near misses by the travel bound gives bitwise the forces of testing them all",
          "[unit][dem][neighbour]") {
  const double d = testing::paper_diameter;
  const double box = 12.0 * d;
  const Vec3 size{{box, box, box}};
  const double skin = 0.4 * d;
  const double time_step = 5e-6;
  const dem::CellGrid grid(size, 1.2 * d + skin);
  const auto walls = dem::slab_walls(size, true);
  const dem::ContactParameters parameters;
  const dem::ContactLaws laws{dem::LinearSpringDashpot(parameters), dem::LinearSpringDashpot(parameters)};

  // A loose cloud (solid fraction about 0.2) with drift velocities of 0.1-1 m/s, one particle in 50
  // three times faster: the list is rebuilt every ten or twenty steps and gaps close over a few to
  // many steps, as in the fluidised bed.
  SplitMix64 random(11);
  std::vector<Vec3> centres(400);
  for (auto& c : centres)
    for (int a = 0; a < 3; ++a) c[a] = random.uniform(0.6 * d, box - 0.6 * d);
  dem::Particles start = testing::paper_particles(centres);
  for (std::size_t i = 0; i < start.size(); ++i) {
    start.radius[i] *= 0.9 + 0.2 * random.uniform();
    const double speed = (i % 50 == 0 ? 3.0 : 1.0) * random.uniform(0.1, 1.0);
    Vec3 direction{{random.uniform(-1.0, 1.0), random.uniform(-1.0, 1.0), random.uniform(-1.0, 1.0)}};
    start.velocity[i] = (speed / norm(direction)) * direction;
  }

  Copy every{start, dem::NeighbourList(skin, dem::NearMisses::test_always), 1.0};
  Copy skipping{start, dem::NeighbourList(skin, dem::NearMisses::skip_by_travel), 1.0};
  Copy underreported{start, dem::NeighbourList(skin, dem::NearMisses::skip_by_travel), 0.25};
  Copy* copies[] = {&every, &skipping, &underreported};
  for (Copy* copy : copies) copy->list.build(copy->particles, walls, grid, {});

  std::int64_t differing_skipping = 0, differing_underreported = 0, skipped = 0, near_misses = 0;
  std::int64_t contacts_begun = 0, rebuilds = 0;
  for (int step = 0; step < 600; ++step) {
    for (std::size_t e = 0; e < skipping.list.n_entries(); ++e) {
      if (skipping.list.in_contact(e)) continue;
      ++near_misses;
      skipped += !skipping.list.may_touch(e);
    }
    std::vector<std::uint8_t> was_in_contact(every.list.n_entries());
    for (std::size_t e = 0; e < every.list.n_entries(); ++e) was_in_contact[e] = every.list.in_contact(e);
    for (Copy* copy : copies) {
      std::fill(copy->particles.force.begin(), copy->particles.force.end(), Vec3{});
      std::fill(copy->particles.torque.begin(), copy->particles.torque.end(), Vec3{});
      dem::add_contact_forces(copy->particles, copy->list, walls, laws, time_step);
    }
    for (std::size_t e = 0; e < every.list.n_entries(); ++e) contacts_begun += every.list.in_contact(e) && !was_in_contact[e];
    auto differs = [&](const Copy& copy) {
      std::int64_t count = 0;
      for (std::size_t i = 0; i < start.size(); ++i)
        count += copy.particles.force[i] != every.particles.force[i] || copy.particles.torque[i] != every.particles.torque[i];
      for (std::size_t e = 0; e < every.list.n_entries(); ++e) count += copy.list.in_contact(e) != every.list.in_contact(e);
      return count;
    };
    differing_skipping += differs(skipping);
    differing_underreported += differs(underreported);

    // The drift (the forces only feed the comparison): reflected at the walls, the same for every copy.
    double largest_move = 0.0;
    for (std::size_t i = 0; i < start.size(); ++i) {
      Vec3& velocity = every.particles.velocity[i];
      const Vec3 old_position = every.particles.position[i];
      for (int a = 0; a < 3; ++a) {
        const double next = old_position[a] + time_step * velocity[a];
        if (next < every.particles.radius[i] || next > box - every.particles.radius[i]) velocity[a] = -velocity[a];
      }
      every.particles.position[i] += time_step * velocity;
      largest_move = std::max(largest_move, norm(every.particles.position[i] - old_position));
    }
    for (Copy* copy : {&skipping, &underreported}) {
      copy->particles.position = every.particles.position;
      copy->particles.velocity = every.particles.velocity;
      copy->list.add_travel(copy->travel_factor * largest_move);
    }
    if (every.list.needs_rebuild(every.particles)) {
      ++rebuilds;
      for (Copy* copy : copies) copy->list.build(copy->particles, walls, grid, copy->list.export_history(copy->particles));
    }
  }

  INFO("skipped " << skipped << " of " << near_misses << " near-miss tests; " << contacts_begun << " contacts begun, "
                  << rebuilds << " rebuilds");
  REQUIRE(rebuilds >= 3);          // the travel restarts at each build
  REQUIRE(contacts_begun >= 100);  // near misses turned into contacts
  CHECK(differing_skipping == 0);
  CHECK(double(skipped) > 0.5 * double(near_misses));  // most tests are skipped
  CHECK(differing_underreported > 0);                  // a bound that is too small is seen
}
