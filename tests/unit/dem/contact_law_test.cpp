// Contact law and pair loop invariants: Newton's third law, the Coulomb bound, and the health check.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/error.hpp"
#include "core/random.hpp"
#include "dem/contact_forces.hpp"
#include "dem/dem_solver.hpp"
#include "support/approx.hpp"
#include "support/dem_builders.hpp"

using namespace freeboard;
using freeboard::testing::approx;

TEST_CASE("contact forces conserve linear momentum to round-off", "[unit][dem][contact]") {
  const double d = testing::paper_diameter;
  const Vec3 size{{10 * d, 10 * d, 10 * d}};
  SplitMix64 random(11);
  std::vector<Vec3> centres(600);
  for (auto& c : centres)
    for (int a = 0; a < 3; ++a) c[a] = random.uniform(2 * d, 8 * d);  // away from the walls
  dem::Particles p = testing::paper_particles(centres);
  for (auto& v : p.velocity)
    for (int a = 0; a < 3; ++a) v[a] = random.uniform(-0.5, 0.5);
  for (auto& w : p.angular_velocity)
    for (int a = 0; a < 3; ++a) w[a] = random.uniform(-500.0, 500.0);
  const dem::CellGrid grid(size, d + 1e-4);
  const auto walls = dem::slab_walls(size, true);
  dem::NeighbourList list(1e-4);
  list.build(p, walls, grid, {});
  const dem::ContactParameters parameters;
  const dem::ContactLaws laws{dem::LinearSpringDashpot(parameters), dem::LinearSpringDashpot(parameters)};
  Vec3 total, largest;
  for (int repeat = 0; repeat < 3; ++repeat) {  // springs non-zero from the second call on
    std::fill(p.force.begin(), p.force.end(), Vec3{});
    const auto statistics = dem::add_contact_forces(p, list, walls, laws, 2.5e-6);
    REQUIRE(statistics.n_contacts > 100);
    REQUIRE(statistics.n_wall_contacts == 0);
    total = {};
    double scale = 0.0;
    for (const Vec3& f : p.force) {
      total += f;
      scale = std::max(scale, norm(f));
    }
    // Pairs add exactly opposite forces; only the summation of ~600 terms rounds.
    CHECK(norm(total) < 1e-12 * scale * double(p.size()));
  }
}

TEST_CASE("tangential force never exceeds the Coulomb limit", "[unit][dem][contact]") {
  const dem::ContactParameters parameters;
  const dem::LinearSpringDashpot law(parameters);
  const Vec3 normal{{0.0, 1.0, 0.0}};
  Vec3 spring;
  double largest_ratio = 0.0;
  for (int step = 0; step < 100; ++step) {
    const double overlap = 1e-5;
    Vec3 tangential;
    const Vec3 force =
        law.force(overlap, normal, {{2.0, 0.0, 0.5}}, law.pair(1e-6, 6e-4), 2.5e-6, step == 0, spring, tangential);
    const double normal_part = std::fabs(dot(force, normal));
    largest_ratio = std::max(largest_ratio, norm(tangential) / normal_part);
  }
  // μ = 0.3, reached and held within rounding.
  CHECK(largest_ratio == approx(0.3, 1e-12, 0.0));
}

TEST_CASE("a non-finite particle state ends the run with a SolverError naming the particle", "[unit][dem][health]") {
  const double d = testing::paper_diameter;
  dem::Particles p = testing::paper_particles({{{5 * d, 5 * d, 5 * d}}, {{7 * d, 5 * d, 5 * d}}});
  dem::DemSolver solver(testing::paper_settings({{10 * d, 10 * d, 10 * d}}), std::move(p));
  solver.step();
  solver.particles().position[1][0] = std::nan("");
  try {
    solver.step();
    FAIL("no error for a NaN position");
  } catch (const SolverError& error) {
    CHECK_THAT(error.what(), Catch::Matchers::Contains("particle 1") && Catch::Matchers::Contains("non-finite"));
  }
}
