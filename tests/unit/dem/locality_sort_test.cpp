// The locality sort: when particles have moved so far since the last sort that a rebuilt neighbour
// list has partners beyond the next block, the solver re-sorts them by cell and rebuilds, so the
// coloured force loop stays parallel (sort_interval 0 still means never).
#include <catch2/catch.hpp>

#include "core/random.hpp"
#include "dem/dem_solver.hpp"
#include "dem/filling.hpp"
#include "support/dem_builders.hpp"

using namespace freeboard;

namespace {

struct SortOutcome {
  int builds = 0;            // list builds seen after a step
  int dependent_builds = 0;  // of them, with a partner beyond block b + 1
};

// 3000 particles placed at random in a 0.5 m long bar of 9.6 x 9.6 mm along x, the slowest axis of the
// cell order (solids fraction 0.06, so they fly freely): right after a sort a block (47 slots) spans
// about five of the 1.44 mm cell slabs across x, and a partner (at most one slab away) lies in the same
// or the next block. Random velocities of up to 2 m/s then carry particles a block's width (8 mm)
// against their slot neighbours within a few thousand steps.
SortOutcome run_bar(std::int64_t sort_interval) {
  const Vec3 size{{0.5, 0.0096, 0.0096}};
  dem::DemSettings settings = testing::paper_settings(size);
  settings.neighbour.sort_interval = sort_interval;
  const auto centres =
      dem::fill_positions({Vec3{}, size}, 3000, testing::paper_diameter, 0.1, dem::FillPattern::random, 5);
  dem::Particles particles = testing::paper_particles(centres);
  SplitMix64 random(11);
  for (auto& v : particles.velocity)
    for (int a = 0; a < 3; ++a) v[a] = random.uniform(-2.0, 2.0);
  dem::DemSolver solver(settings, std::move(particles));
  SortOutcome outcome;
  std::int64_t builds_before = 0;
  for (int step = 0; step < 4000; ++step) {
    solver.step();
    if (solver.neighbour_list().n_builds() == builds_before) continue;
    builds_before = solver.neighbour_list().n_builds();
    ++outcome.builds;
    if (!solver.neighbour_list().blocks_are_independent()) ++outcome.dependent_builds;
  }
  return outcome;
}

}  // namespace

TEST_CASE("a rebuilt list whose blocks are no longer independent is re-sorted, unless sorting is off", "[unit][dem]") {
  // Never sorting again: the scrambled order leaves dependent lists, so the column does what the test needs.
  const SortOutcome never = run_bar(0);
  INFO("sort_interval 0: " << never.dependent_builds << " of " << never.builds << " builds dependent");
  REQUIRE(never.builds > 10);
  REQUIRE(never.dependent_builds > 0);
  // An interval far beyond the run: only the adaptive sort acts, and every list the loop sees is independent.
  const SortOutcome adaptive = run_bar(1000000);
  INFO("sort_interval 1e6: " << adaptive.dependent_builds << " of " << adaptive.builds << " builds dependent");
  CHECK(adaptive.builds > 10);
  CHECK(adaptive.dependent_builds == 0);
}
