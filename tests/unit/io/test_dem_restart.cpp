// A DEM run stopped, checkpointed to HDF5, read back and continued is bitwise the same as the run that
// was never interrupted (positions, velocities, spins and contact springs), for both integrators.
#include <catch2/catch.hpp>

#include <cstring>

#include "core/random.hpp"
#include "dem/dem_solver.hpp"
#include "dem/filling.hpp"
#include "io/dem_checkpoint.hpp"
#include "io_test_support.hpp"
#include "support/dem_builders.hpp"

using namespace freeboard;

namespace {

dem::DemSolver lively_bed(dem::IntegratorKind integrator) {
  const Vec3 size{{0.03, 0.03, 0.0096}};
  dem::DemSettings settings = testing::paper_settings(size, true);
  settings.integrator = integrator;
  settings.neighbour.sort_interval = 40;
  const auto centres =
      dem::fill_positions({Vec3{}, size}, 1500, testing::paper_diameter, 0.1, dem::FillPattern::lattice, 5);
  dem::Particles particles = testing::paper_particles(centres);
  SplitMix64 random(6);  // fast enough that the list is rebuilt and re-sorted between the checkpoints
  for (auto& v : particles.velocity)
    for (int a = 0; a < 3; ++a) v[a] = random.uniform(-1.0, 1.0);
  return dem::DemSolver(settings, std::move(particles));
}

template <typename T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace

TEST_CASE("a DEM run resumed from an HDF5 checkpoint continues bit for bit", "[unit][io][restart]") {
  const testing::TemporaryDirectory directory("dem_restart");
  for (auto integrator : {dem::IntegratorKind::adams_bashforth_3, dem::IntegratorKind::velocity_verlet}) {
    dem::DemSolver uninterrupted = lively_bed(integrator);
    for (int step = 0; step < 300; ++step) uninterrupted.step();

    dem::DemSolver first_half = lively_bed(integrator);
    for (int step = 0; step < 150; ++step) first_half.step();
    const auto path = directory.path() / "checkpoint.h5";
    const io::TimeLoopState loop{first_half.time(),
                                 first_half.step_count(),
                                 first_half.steps_since_sort(),
                                 {{"forces_are_current", first_half.forces_are_current() ? 1 : 0}}};
    io::write_dem_checkpoint_file(path, first_half.particles(), first_half.contact_history(), loop, {},
                                  first_half.neighbour_list().reference_position());

    io::DemCheckpoint saved = io::read_dem_checkpoint_file(path);
    dem::DemSolver resumed = lively_bed(integrator);
    resumed.restore(std::move(saved.particles), saved.contacts, saved.neighbour_reference_position, saved.loop.time,
                    saved.loop.step, saved.loop.n_steps_since_sort, saved.loop.counters.at("forces_are_current") != 0);
    for (int step = 0; step < 150; ++step) resumed.step();

    REQUIRE(uninterrupted.neighbour_list().n_builds() > 3);
    const auto& a = uninterrupted.particles();
    const auto& b = resumed.particles();
    CHECK(a.id == b.id);
    CHECK(same_bits(a.position, b.position));
    CHECK(same_bits(a.velocity, b.velocity));
    CHECK(same_bits(a.angular_velocity, b.angular_velocity));
    CHECK(uninterrupted.time() == resumed.time());
    const auto springs_a = uninterrupted.contact_history();
    const auto springs_b = resumed.contact_history();
    REQUIRE(springs_a.size() == springs_b.size());
    CHECK(std::memcmp(springs_a.data(), springs_b.data(), springs_a.size() * sizeof(dem::ContactRecord)) == 0);
  }
}
