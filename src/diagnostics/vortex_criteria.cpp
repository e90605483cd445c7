// Vortex criteria: see vortex_criteria.hpp.
#include "diagnostics/vortex_criteria.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace freeboard::diagnostics {

namespace {

// (1/N) sum_M sin(angle from PM to u_M - reference) over the gas cells of the window of (i, j); nullopt
// under the gas-fraction rule. `reference` is a fixed velocity, or the window mean when absent.
std::optional<double> graftieaux_sum(const VortexPlane& plane, int i, int j, const CriteriaParameters& parameters,
                                     const std::optional<PlaneVector>& reference) {
  if (!plane.is_gas_cell(i, j)) return std::nullopt;
  const int r = parameters.gamma_radius;
  PlaneVector mean = plane.velocity[plane.at(i, j)];
  int n_gas = 0;
  for (int dj = -r; dj <= r; ++dj)
    for (int di = -r; di <= r; ++di) {
      if ((di == 0 && dj == 0) || !plane.is_gas_cell(i + di, j + dj)) continue;
      ++n_gas;
      const PlaneVector& velocity = plane.velocity[plane.at(i + di, j + dj)];
      for (std::size_t a = 0; a < 2; ++a) mean[a] += velocity[a];
    }
  const int n_window = (2 * r + 1) * (2 * r + 1) - 1;
  if (n_gas == 0 || n_gas < parameters.min_window_fraction * n_window) return std::nullopt;
  for (std::size_t a = 0; a < 2; ++a) mean[a] /= double(n_gas + 1);
  const PlaneVector frame = reference.value_or(mean);
  double sum = 0.0;
  for (int dj = -r; dj <= r; ++dj)
    for (int di = -r; di <= r; ++di) {
      if ((di == 0 && dj == 0) || !plane.is_gas_cell(i + di, j + dj)) continue;
      const PlaneVector& velocity = plane.velocity[plane.at(i + di, j + dj)];
      const PlaneVector arm = {di * plane.spacing[0], dj * plane.spacing[1]};
      const PlaneVector relative = {velocity[0] - frame[0], velocity[1] - frame[1]};
      const double speed = std::hypot(relative[0], relative[1]);
      if (speed == 0.0) continue;
      sum += (arm[0] * relative[1] - arm[1] * relative[0]) / (std::hypot(arm[0], arm[1]) * speed);
    }
  return sum / n_gas;
}

// d(velocity component c)/d(axis a) at (i, j) between gas neighbours; nullopt when neither is gas.
std::optional<double> derivative(const VortexPlane& plane, int i, int j, std::size_t c, int a) {
  const int step_i = a == 0 ? 1 : 0, step_j = a == 1 ? 1 : 0;
  const bool has_low = plane.is_gas_cell(i - step_i, j - step_j);
  const bool has_high = plane.is_gas_cell(i + step_i, j + step_j);
  if (!has_low && !has_high) return std::nullopt;
  const double high = plane.velocity[plane.at(has_high ? i + step_i : i, has_high ? j + step_j : j)][c];
  const double low = plane.velocity[plane.at(has_low ? i - step_i : i, has_low ? j - step_j : j)][c];
  const double distance = (has_low && has_high ? 2.0 : 1.0) * plane.spacing[std::size_t(a)];
  return (high - low) / distance;
}

}  // namespace

double gamma1_at(const VortexPlane& plane, int i, int j, const CriteriaParameters& parameters,
                 const PlaneVector& frame_velocity) {
  return graftieaux_sum(plane, i, j, parameters, frame_velocity).value_or(0.0);
}

VortexCriteria vortex_criteria(const VortexPlane& plane, const CriteriaParameters& parameters) {
  const std::size_t n = plane.velocity.size();
  VortexCriteria criteria{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0),
                          std::vector<double>(n, 0.0)};
  for (int j = 0; j < plane.n_y; ++j)
    for (int i = 0; i < plane.n_x; ++i) {
      const std::size_t k = plane.at(i, j);
      criteria.gamma1[k] = graftieaux_sum(plane, i, j, parameters, PlaneVector{0.0, 0.0}).value_or(0.0);
      criteria.gamma2[k] = graftieaux_sum(plane, i, j, parameters, std::nullopt).value_or(0.0);
      if (!plane.is_gas_cell(i, j)) continue;
      // gradient[c][a] = d u_c / d x_a.
      double gradient[2][2];
      bool is_defined = true;
      for (std::size_t c = 0; c < 2; ++c)
        for (int a = 0; a < 2; ++a) {
          const std::optional<double> value = derivative(plane, i, j, c, a);
          is_defined = is_defined && value.has_value();
          gradient[c][a] = value.value_or(0.0);
        }
      if (!is_defined) continue;
      const double trace = gradient[0][0] + gradient[1][1];
      const double determinant = gradient[0][0] * gradient[1][1] - gradient[0][1] * gradient[1][0];
      criteria.swirling_strength[k] = std::sqrt(std::max(determinant - 0.25 * trace * trace, 0.0));
      criteria.vorticity[k] = gradient[1][0] - gradient[0][1];
    }
  return criteria;
}

}  // namespace freeboard::diagnostics
