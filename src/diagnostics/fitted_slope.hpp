// The least-squares slope of values over times: rise velocities of bubble tracks (bubble_tracker.hpp),
// the spreading and rise of vortex pairs (vortex_pairs.hpp).
//
// slope = sum (t - <t>)(y - <y>) / sum (t - <t>)^2, 0 for fewer than two samples.
#pragma once

#include <cstddef>
#include <vector>

namespace freeboard::diagnostics {

inline double fitted_slope(const std::vector<double>& times, const std::vector<double>& values) {
  const std::size_t n = times.size();
  if (n < 2) return 0.0;
  double mean_t = 0.0, mean_y = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    mean_t += times[k] / double(n);
    mean_y += values[k] / double(n);
  }
  double covariance = 0.0, variance = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    covariance += (times[k] - mean_t) * (values[k] - mean_y);
    variance += (times[k] - mean_t) * (times[k] - mean_t);
  }
  return covariance / variance;
}

}  // namespace freeboard::diagnostics
