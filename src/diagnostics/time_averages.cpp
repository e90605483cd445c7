// TimeAverages: see time_averages.hpp.
#include "diagnostics/time_averages.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "diagnostics/particle_cell_velocity.hpp"
#include "flow/cell_centred_velocity.hpp"

namespace freeboard::diagnostics {

TimeAverages::TimeAverages(const StaggeredGrid& grid, double start_time) : m_grid(grid) {
  const auto n = std::size_t(grid.n_cells_total());
  m_sums.start_time = start_time;
  m_sums.void_fraction.assign(n, 0.0);
  m_sums.interstitial_velocity.assign(3 * n, 0.0);
  m_sums.superficial_velocity.assign(3 * n, 0.0);
  m_sums.particle_momentum.assign(3 * n, 0.0);
  m_sums.particle_volume.assign(n, 0.0);
}

void TimeAverages::add_sample(double time, double time_step, const flow::FlowState& gas,
                              const dem::Particles& particles) {
  if (!(time > m_sums.start_time)) return;
  for_each_interior(gas.pressure.layout, [&](const Index3& cell) {
    const long k = m_grid.linear_index(cell);
    m_sums.void_fraction[k] += time_step * gas.void_fraction(cell);
    const Vec3 interstitial = flow::interstitial_velocity_at(gas, cell);
    const Vec3 superficial = flow::superficial_velocity_at(gas, cell);
    for (int a = 0; a < 3; ++a) {
      m_sums.interstitial_velocity[3 * k + a] += time_step * interstitial[a];
      m_sums.superficial_velocity[3 * k + a] += time_step * superficial[a];
    }
  });
  // The deposition goes in slot order: the sums are bitwise reproducible for a given run, which a restart needs.
  deposit_particle_momentum(m_grid, particles, time_step, m_sums.particle_volume, m_sums.particle_momentum);
  if (m_sums.n_samples == 0) m_sums.first_sample_time = time;
  m_sums.last_sample_time = time;
  m_sums.sampled_time += time_step;
  ++m_sums.n_samples;
}

void TimeAverages::restore(TimeAverageSums sums) {
  const auto n = std::size_t(m_grid.n_cells_total());
  FREEBOARD_CHECK(sums.void_fraction.size() == n && sums.interstitial_velocity.size() == 3 * n &&
                      sums.superficial_velocity.size() == 3 * n && sums.particle_momentum.size() == 3 * n &&
                      sums.particle_volume.size() == n,
                  IoError,
                  "time averages: the checkpointed sums do not fit the case's "
                      << m_grid.n_cells[0] << " x " << m_grid.n_cells[1] << " x " << m_grid.n_cells[2] << " cells");
  m_sums = std::move(sums);
}

TimeAverageFields TimeAverages::means() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double span = m_sums.sampled_time;
  TimeAverageFields fields;
  auto mean = [&](const std::vector<double>& sum) {
    std::vector<double> result(sum.size(), nan);
    if (span > 0.0)
      for (std::size_t k = 0; k < sum.size(); ++k) result[k] = sum[k] / span;
    return result;
  };
  fields.void_fraction = mean(m_sums.void_fraction);
  fields.interstitial_velocity = mean(m_sums.interstitial_velocity);
  fields.superficial_velocity = mean(m_sums.superficial_velocity);
  fields.particle_velocity = mean_particle_velocity(m_sums.particle_volume, m_sums.particle_momentum);
  return fields;
}

}  // namespace freeboard::diagnostics
