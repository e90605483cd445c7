// Time averages: samples before the start time do not count, samples are weighted by their length,
// cell-centred gas velocities come from the faces, the particle velocity is solids-volume weighted and
// NaN where no particle was; sums that do not fit the grid are refused.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/error.hpp"
#include "core/sphere.hpp"
#include "diagnostics/time_averages.hpp"

using namespace freeboard;

namespace {

// 2 x 2 x 1 cells of 1 cm.
const StaggeredGrid grid = StaggeredGrid::box({2, 2, 1}, {{0.02, 0.02, 0.01}});

flow::FlowState uniform_gas(double void_fraction, double vertical_velocity) {
  flow::FlowState gas(grid, 101325.0, 1.2);
  for (double& value : gas.void_fraction.values) value = void_fraction;
  for (double& value : gas.velocity[Axis::y].values) value = vertical_velocity;
  return gas;
}

dem::Particles two_particles_in_cell_zero(double slow, double fast) {
  dem::Particles particles;
  particles.add(0, 0, 1e-3, 1.0, {{0.004, 0.004, 0.005}});
  particles.add(1, 0, 2e-3, 1.0, {{0.006, 0.006, 0.005}});
  particles.velocity[0] = {{0.0, slow, 0.0}};
  particles.velocity[1] = {{0.0, fast, 0.0}};
  return particles;
}

}  // namespace

TEST_CASE("time averages weight samples by their length and ignore those before the start", "[unit][diagnostics]") {
  diagnostics::TimeAverages averages(grid, 0.1);
  const dem::Particles particles = two_particles_in_cell_zero(0.0, 0.0);
  averages.add_sample(0.05, 0.01, uniform_gas(0.9, 10.0), particles);  // before the start: ignored
  CHECK_FALSE(averages.has_samples());
  averages.add_sample(0.11, 0.01, uniform_gas(0.4, 1.0), particles);
  averages.add_sample(0.14, 0.03, uniform_gas(0.8, 3.0), particles);
  const diagnostics::TimeAverageFields means = averages.means();
  CHECK(averages.sums().n_samples == 2);
  CHECK(averages.sums().sampled_time == Approx(0.04));
  CHECK(averages.sums().first_sample_time == 0.11);
  CHECK(averages.sums().last_sample_time == 0.14);
  // (0.4 * 0.01 + 0.8 * 0.03) / 0.04 = 0.7; u_y (1 * 0.01 + 3 * 0.03) / 0.04 = 2.5; U_y with eps on faces.
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(means.void_fraction[k] == Approx(0.7).epsilon(1e-14));
    CHECK(means.interstitial_velocity[3 * k + 1] == Approx(2.5).epsilon(1e-14));
    CHECK(means.interstitial_velocity[3 * k + 0] == 0.0);
    CHECK(means.superficial_velocity[3 * k + 1] == Approx((0.4 * 1.0 * 0.01 + 0.8 * 3.0 * 0.03) / 0.04).epsilon(1e-14));
  }
}

TEST_CASE("the averaged particle velocity is solids-volume weighted and NaN where no particle was",
          "[unit][diagnostics]") {
  diagnostics::TimeAverages averages(grid, 0.0);
  averages.add_sample(0.01, 0.01, uniform_gas(0.5, 0.0), two_particles_in_cell_zero(1.0, -1.0));
  averages.add_sample(0.02, 0.01, uniform_gas(0.5, 0.0), two_particles_in_cell_zero(3.0, 1.0));
  const diagnostics::TimeAverageFields means = averages.means();
  const double small = sphere_volume(1e-3), large = sphere_volume(2e-3);
  // Both in cell (0, 0): (V1 (1 + 3) + V2 (-1 + 1)) / (2 (V1 + V2)).
  CHECK(means.particle_velocity[1] == Approx(4.0 * small / (2.0 * (small + large))).epsilon(1e-14));
  CHECK(means.particle_velocity[0] == 0.0);
  for (std::size_t k = 1; k < 4; ++k) CHECK(std::isnan(means.particle_velocity[3 * k + 1]));
}

TEST_CASE("time averages refuse sums that do not fit the grid", "[unit][diagnostics]") {
  diagnostics::TimeAverages averages(grid, 0.0);
  diagnostics::TimeAverages other(StaggeredGrid::box({3, 2, 1}, {{0.03, 0.02, 0.01}}), 0.0);
  CHECK_THROWS_AS(averages.restore(other.sums()), IoError);
  diagnostics::TimeAverageSums same = averages.sums();
  same.sampled_time = 2.0;
  averages.restore(same);
  CHECK(averages.sums().sampled_time == 2.0);
}
