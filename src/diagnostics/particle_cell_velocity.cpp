// Particle velocity per gas cell: see particle_cell_velocity.hpp.
#include "diagnostics/particle_cell_velocity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sphere.hpp"

namespace freeboard::diagnostics {

void deposit_particle_momentum(const StaggeredGrid& grid, const dem::Particles& particles, double weight,
                               std::vector<double>& volume, std::vector<double>& momentum) {
  for (std::size_t i = 0; i < particles.size(); ++i) {
    Index3 cell;
    for (int a = 0; a < 3; ++a) {
      const int found = int(std::floor((particles.position[i][a] - grid.origin[a]) / grid.spacing[a]));
      cell[a] = std::min(std::max(found, 0), grid.n_cells[a] - 1);
    }
    const long k = grid.linear_index(cell);
    const double weighted_volume = weight * sphere_volume(particles.radius[i]);
    volume[std::size_t(k)] += weighted_volume;
    for (int a = 0; a < 3; ++a) momentum[std::size_t(3 * k + a)] += weighted_volume * particles.velocity[i][a];
  }
}

std::vector<double> mean_particle_velocity(const std::vector<double>& volume, const std::vector<double>& momentum) {
  std::vector<double> velocity(momentum.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < volume.size(); ++k)
    if (volume[k] > 0.0)
      for (std::size_t a = 0; a < 3; ++a) velocity[3 * k + a] = momentum[3 * k + a] / volume[k];
  return velocity;
}

std::vector<double> cell_particle_velocity(const StaggeredGrid& grid, const dem::Particles& particles) {
  const auto n = std::size_t(grid.n_cells_total());
  std::vector<double> volume(n, 0.0), momentum(3 * n, 0.0);
  deposit_particle_momentum(grid, particles, 1.0, volume, momentum);
  return mean_particle_velocity(volume, momentum);
}

}  // namespace freeboard::diagnostics
