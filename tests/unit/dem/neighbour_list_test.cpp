// The Verlet list finds exactly the pairs of a brute-force search, before and after moves, rebuilds
// and re-sorts, carries every contact spring to the same pair of ids, and keeps each row's contacts
// first in an order that a list restored from a checkpoint reproduces.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <utility>

#include "core/random.hpp"
#include "dem/contact_forces.hpp"
#include "dem/neighbour_list.hpp"
#include "support/dem_builders.hpp"

using namespace freeboard;

namespace {

using IdPair = std::pair<dem::ParticleId, dem::ParticleId>;

// Dense random cloud (overlaps allowed): about 0.5 solid fraction in a 12 d box.
dem::Particles random_cloud(std::uint64_t seed, int count, double box) {
  SplitMix64 random(seed);
  std::vector<Vec3> centres(count);
  for (auto& c : centres)
    for (int a = 0; a < 3; ++a) c[a] = random.uniform(0.0, box);
  dem::Particles p = testing::paper_particles(centres);
  // A few different radii so that the cutoff R_i + R_j + skin is exercised.
  for (std::size_t i = 0; i < p.size(); ++i) p.radius[i] *= 0.8 + 0.4 * random.uniform();
  return p;
}

std::set<IdPair> brute_force_contacts(const dem::Particles& p) {
  std::set<IdPair> pairs;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (norm(p.position[j] - p.position[i]) < p.radius[i] + p.radius[j]) pairs.insert(std::minmax(p.id[i], p.id[j]));
  return pairs;
}

std::set<IdPair> listed_contacts(const dem::Particles& p, const dem::NeighbourList& list) {
  std::set<IdPair> pairs;
  for (std::size_t i = 0; i < list.n_rows(); ++i)
    for (std::uint32_t e = list.row_begin(i); e < list.row_end(i); ++e) {
      const std::uint32_t j = list.partner(e);
      if (dem::is_wall_partner(j)) continue;
      if (norm(p.position[j] - p.position[i]) < p.radius[i] + p.radius[j]) pairs.insert(std::minmax(p.id[i], p.id[j]));
    }
  return pairs;
}

}  // namespace

TEST_CASE("neighbour list matches brute force through moves, rebuilds and re-sorts", "[unit][dem][neighbour]") {
  const double box = 12.0 * testing::paper_diameter;
  const Vec3 size{{box, box, box}};
  const double skin = 0.2 * testing::paper_diameter;
  const dem::CellGrid grid(size, 1.2 * testing::paper_diameter + skin);  // largest diameter 1.2 d
  const auto walls = dem::slab_walls(size, true);
  SplitMix64 random(99);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    dem::Particles p = random_cloud(seed, 1700, box);
    dem::NeighbourList list(skin);
    list.build(p, walls, grid, {});
    CHECK(listed_contacts(p, list) == brute_force_contacts(p));

    // Moves of up to skin/2 per particle: the list must stay complete without a rebuild.
    for (auto& x : p.position)
      for (int a = 0; a < 3; ++a) x[a] += random.uniform(-0.28, 0.28) * skin;
    CHECK_FALSE(list.needs_rebuild(p));
    CHECK(listed_contacts(p, list) == brute_force_contacts(p));

    // Larger moves trigger a rebuild; after a random permutation (a re-sort) it is again exact.
    for (auto& x : p.position) x[0] += random.uniform(-1.0, 1.0) * skin;
    CHECK(list.needs_rebuild(p));
    std::vector<std::uint32_t> order(p.size());
    for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
    for (std::size_t k = order.size() - 1; k > 0; --k) std::swap(order[k], order[random.next() % (k + 1)]);
    p.permute(order);
    list.build(p, walls, grid, {});
    CHECK(listed_contacts(p, list) == brute_force_contacts(p));
  }
}

TEST_CASE("contact springs follow their pair of ids through a rebuild with re-sort", "[unit][dem][neighbour]") {
  const double box = 12.0 * testing::paper_diameter;
  const Vec3 size{{box, box, box}};
  const double skin = 0.2 * testing::paper_diameter;
  const dem::CellGrid grid(size, 1.2 * testing::paper_diameter + skin);
  const auto walls = dem::slab_walls(size, true);
  dem::Particles p = random_cloud(5, 1500, box);
  dem::NeighbourList list(skin);
  list.build(p, walls, grid, {});
  // A spring value unique to each (row id, partner id) pair, as seen from the row particle.
  // Small integers, so that the single-precision store holds them exactly.
  auto spring_of = [](dem::ParticleId a, std::uint32_t b) { return Vec3{{double(a), double(b % 65536u), 1.0}}; };
  for (std::size_t i = 0; i < list.n_rows(); ++i)
    for (std::uint32_t e = list.row_begin(i); e < list.row_end(i); ++e) {
      const std::uint32_t j = list.partner(e);
      list.set_displacement(e, spring_of(p.id[i], dem::is_wall_partner(j) ? j : p.id[j]));
      list.set_in_contact(e, true);
    }
  const auto history = list.export_history(p);

  std::vector<std::uint32_t> order(p.size());
  for (std::uint32_t k = 0; k < order.size(); ++k)
    order[k] = std::uint32_t(order.size() - 1 - k);  // reversal flips every pair
  p.permute(order);
  list.build(p, walls, grid, history);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < list.n_rows(); ++i)
    for (std::uint32_t e = list.row_begin(i); e < list.row_end(i); ++e) {
      const std::uint32_t j = list.partner(e);
      if (dem::is_wall_partner(j)) {
        CHECK(list.displacement(e) == spring_of(p.id[i], j));
      } else {
        // Stored in the other particle's row before: the spring seen from here is its negative.
        CHECK(list.displacement(e) == -spring_of(p.id[j], p.id[i]));
      }
      CHECK(list.in_contact(e));
      ++checked;
    }
  CHECK(checked == history.size());
}

TEST_CASE("rows keep their contacts first, and a restored list visits the entries in the same order",
          "[unit][dem][neighbour]") {
  const double box = 12.0 * testing::paper_diameter;
  const Vec3 size{{box, box, box}};
  const double skin = 0.2 * testing::paper_diameter;
  const dem::CellGrid grid(size, 1.2 * testing::paper_diameter + skin);
  const auto walls = dem::slab_walls(size, true);
  dem::Particles p = random_cloud(7, 1500, box);
  dem::NeighbourList list(skin);
  list.build(p, walls, grid, {});
  const dem::ContactParameters parameters;
  const dem::ContactLaws laws{dem::LinearSpringDashpot(parameters), dem::LinearSpringDashpot(parameters)};
  SplitMix64 random(3);
  std::int64_t changed_rows = 0;
  for (int step = 0; step < 6; ++step) {
    std::vector<std::uint8_t> before(list.n_entries());
    for (std::size_t e = 0; e < list.n_entries(); ++e) before[e] = list.in_contact(e);
    std::fill(p.force.begin(), p.force.end(), Vec3{});
    std::fill(p.torque.begin(), p.torque.end(), Vec3{});
    dem::add_contact_forces(p, list, walls, laws, 2.5e-6);
    for (std::size_t e = 0; e < list.n_entries(); ++e) changed_rows += before[e] != list.in_contact(e);
    // Moves within skin/2 in total, so that contacts begin and end without a rebuild.
    for (auto& x : p.position)
      for (int a = 0; a < 3; ++a) x[a] += random.uniform(-0.04, 0.04) * skin;
  }
  REQUIRE_FALSE(list.needs_rebuild(p));
  REQUIRE(changed_rows > 100);  // the reordering was exercised

  for (std::size_t i = 0; i < list.n_rows(); ++i) {
    for (std::uint32_t e = list.row_begin(i); e < list.row_end(i); ++e) {
      CHECK(list.in_contact(e) == (e < list.contacts_end(i)));
      const bool same_part = e > list.row_begin(i) && list.in_contact(e) == list.in_contact(e - 1);
      if (same_part) CHECK(list.partner(e - 1) < list.partner(e));
    }
  }
  dem::NeighbourList restored(skin);
  restored.restore(p, walls, grid, list.export_history(p), list.reference_position());
  REQUIRE(restored.n_entries() == list.n_entries());
  std::size_t differing = 0;
  for (std::size_t e = 0; e < list.n_entries(); ++e)
    differing += restored.partner(e) != list.partner(e) || restored.in_contact(e) != list.in_contact(e) ||
                 restored.displacement(e) != list.displacement(e);
  CHECK(differing == 0);
}
