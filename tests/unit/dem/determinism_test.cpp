// Determinism: the same case gives bitwise the same trajectory, run twice and on 1 or 2 threads.
#include <catch2/catch.hpp>

#include <cstring>

#include <omp.h>

#include "core/random.hpp"
#include "dem/dem_solver.hpp"
#include "dem/filling.hpp"
#include "support/dem_builders.hpp"

using namespace freeboard;

namespace {

dem::Particles run_bed(int threads, dem::IntegratorKind integrator) {
  omp_set_num_threads(threads);
  const Vec3 size{{0.03, 0.03, 0.0096}};
  dem::DemSettings settings = testing::paper_settings(size, true);
  settings.integrator = integrator;
  settings.neighbour.sort_interval = 50;
  auto centres = dem::fill_positions({Vec3{}, size}, 3000, testing::paper_diameter, 0.1, dem::FillPattern::lattice, 3);
  dem::Particles particles = testing::paper_particles(centres);
  SplitMix64 random(8);  // lively enough that the list is rebuilt and re-sorted several times
  for (auto& v : particles.velocity)
    for (int a = 0; a < 3; ++a) v[a] = random.uniform(-1.0, 1.0);
  dem::DemSolver solver(settings, std::move(particles));
  for (int step = 0; step < 400; ++step) solver.step();
  REQUIRE(solver.neighbour_list().n_builds() > 3);
  return solver.particles();
}

bool bitwise_equal(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

}  // namespace

TEST_CASE("DEM trajectories are bitwise reproducible for any thread count", "[unit][dem][determinism]") {
  const int threads_before = omp_get_max_threads();
  for (auto integrator : {dem::IntegratorKind::adams_bashforth_3, dem::IntegratorKind::velocity_verlet}) {
    const dem::Particles first = run_bed(2, integrator);
    const dem::Particles again = run_bed(2, integrator);
    const dem::Particles serial = run_bed(1, integrator);
    CHECK(first.id == again.id);
    CHECK(bitwise_equal(first.position, again.position));
    CHECK(bitwise_equal(first.angular_velocity, again.angular_velocity));
    CHECK(first.id == serial.id);
    CHECK(bitwise_equal(first.position, serial.position));
    CHECK(bitwise_equal(first.velocity, serial.velocity));
  }
  omp_set_num_threads(threads_before);
}
