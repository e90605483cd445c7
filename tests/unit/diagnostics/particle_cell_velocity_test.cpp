// The cell particle velocity of a gas frame: the solids-volume-weighted mean velocity of the particles
// whose centres lie in a cell, NaN in empty cells, particles outside the grid counted in the nearest
// cell; and the same deposition as the time averages', bit for bit.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/sphere.hpp"
#include "diagnostics/particle_cell_velocity.hpp"
#include "diagnostics/time_averages.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using freeboard::testing::approx;

namespace {

// 2 x 2 x 1 cells of 1 cm.
const StaggeredGrid grid = StaggeredGrid::box({2, 2, 1}, {{0.02, 0.02, 0.01}});

// Two particles of 1 and 2 mm radius in cell (0, 0), one of 1 mm in cell (1, 1) and one above the top
// of cell (1, 1) (outside the grid: clamped into it).
dem::Particles four_particles() {
  dem::Particles particles;
  particles.add(0, 0, 1e-3, 1.0, {{0.004, 0.004, 0.005}});
  particles.add(1, 0, 2e-3, 1.0, {{0.006, 0.006, 0.005}});
  particles.add(2, 0, 1e-3, 1.0, {{0.015, 0.015, 0.005}});
  particles.add(3, 0, 1e-3, 1.0, {{0.015, 0.025, 0.005}});
  particles.velocity = {{{0.5, 1.0, 0.0}}, {{0.0, -1.0, 0.25}}, {{0.0, 0.3, 0.0}}, {{0.0, 0.7, 0.0}}};
  return particles;
}

}  // namespace

TEST_CASE("the cell particle velocity is solids-volume weighted and NaN in empty cells", "[unit][diagnostics]") {
  const std::vector<double> velocity = diagnostics::cell_particle_velocity(grid, four_particles());
  REQUIRE(velocity.size() == 12);
  const double small = sphere_volume(1e-3), large = sphere_volume(2e-3);
  // Cell (0, 0): (V1 v1 + V2 v2) / (V1 + V2) per axis; a few operations on exact inputs: round-off.
  CHECK(velocity[0] == approx(0.5 * small / (small + large), 1e-15, 1e-14));
  CHECK(velocity[1] == approx((small - large) / (small + large), 1e-15, 1e-14));
  CHECK(velocity[2] == approx(0.25 * large / (small + large), 1e-15, 1e-14));
  // Cells (1, 0) and (0, 1) are empty.
  for (const std::size_t k : {std::size_t(1), std::size_t(2)})
    for (std::size_t a = 0; a < 3; ++a) CHECK(std::isnan(velocity[3 * k + a]));
  // Cell (1, 1): two equal particles at 0.3 and 0.7 m/s, the one above the grid clamped into it.
  CHECK(velocity[3 * 3 + 1] == approx(0.5, 1e-15, 1e-14));
}

TEST_CASE("the cell particle velocity is the time averages' deposition, bit for bit", "[unit][diagnostics]") {
  const dem::Particles particles = four_particles();
  diagnostics::TimeAverages averages(grid, 0.0);
  flow::FlowState gas(grid, 101325.0, 1.2);
  averages.add_sample(0.01, 0.01, gas, particles);
  const diagnostics::TimeAverageSums& sums = averages.sums();
  // The same function with the step as the weight: the same sums, in the same order.
  std::vector<double> volume(4, 0.0), momentum(12, 0.0);
  diagnostics::deposit_particle_momentum(grid, particles, 0.01, volume, momentum);
  CHECK(volume == sums.particle_volume);
  CHECK(momentum == sums.particle_momentum);
  // One sample's mean equals the instantaneous field up to the weight dividing out (V dt v / (V dt)).
  const std::vector<double> mean = averages.means().particle_velocity,
                            instant = diagnostics::cell_particle_velocity(grid, particles);
  for (std::size_t k = 0; k < 12; ++k) {
    if (std::isnan(instant[k])) {
      CHECK(std::isnan(mean[k]));
      continue;
    }
    CHECK(mean[k] == approx(instant[k], 1e-15, 1e-14));  // dt in numerator and denominator: round-off
  }
}
