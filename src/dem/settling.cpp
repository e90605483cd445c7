// Settling with background viscous damping until the bed is at rest.
#include "dem/settling.hpp"

#include <algorithm>
#include <cmath>

namespace freeboard::dem {

SettleReport settle_bed(DemSolver& solver, double minimum_time, double maximum_time, double speed_limit,
                        double damping_rate) {
  solver.set_external_forces([damping_rate](Particles& p) {
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) p.force[i] -= (damping_rate * p.mass[i]) * p.velocity[i];
  });
  SettleReport report;
  const double start = solver.time();
  const int check_every = 200;
  while (solver.time() - start < maximum_time) {
    for (int k = 0; k < check_every; ++k) solver.step();
    const Particles& p = solver.particles();
    double largest_squared = 0.0, kinetic = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double speed_squared = dot(p.velocity[i], p.velocity[i]);
      largest_squared = std::max(largest_squared, speed_squared);
      kinetic += 0.5 * p.mass[i] * speed_squared;
    }
    report.largest_speed = std::sqrt(largest_squared);
    report.kinetic_energy_per_particle = kinetic / double(p.size());
    double mean_square = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) mean_square += dot(p.velocity[i], p.velocity[i]);
    report.rms_speed = std::sqrt(mean_square / double(p.size()));
    if (solver.time() - start >= minimum_time && report.rms_speed < speed_limit) {
      report.has_settled = true;
      break;
    }
  }
  report.settle_time = solver.time() - start;
  solver.set_external_forces({});
  return report;
}

}  // namespace freeboard::dem
