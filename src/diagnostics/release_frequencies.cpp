// Release-class frequencies: see release_frequencies.hpp.
#include "diagnostics/release_frequencies.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace freeboard::diagnostics {

ProportionInterval wilson_interval(int k, int n, double z) {
  const double p = double(k) / n, z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half_width = z / denominator * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At k = 0 the lower bound is exactly 0 and at k = n the upper exactly 1; the formula gives them
  // only to round-off (5.6e-17 for k = 0 of 3), so they are set.
  return {k == 0 ? 0.0 : std::max(0.0, centre - half_width), k == n ? 1.0 : std::min(1.0, centre + half_width)};
}

std::vector<ClassFrequency> class_frequencies(const std::vector<EruptionEvent>& events) {
  std::vector<ClassFrequency> frequencies(static_cast<std::size_t>(n_release_classes));
  const int n = int(events.size());
  for (int c = 0; c < n_release_classes; ++c) {
    ClassFrequency& frequency = frequencies[std::size_t(c)];
    frequency.release_class = static_cast<ReleaseClass>(c);
    for (const EruptionEvent& event : events) frequency.count += event.release_class == frequency.release_class;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    frequency.fraction = n > 0 ? double(frequency.count) / n : nan;
    frequency.interval = n > 0 ? wilson_interval(frequency.count, n) : ProportionInterval{nan, nan};
  }
  return frequencies;
}

std::vector<double> bubble_regimes(const std::vector<EruptionEvent>& events,
                                   double interstitial_minimum_fluidisation_velocity) {
  std::vector<double> regimes;
  for (const EruptionEvent& event : events)
    regimes.push_back(interstitial_minimum_fluidisation_velocity > 0.0 &&
                              event.track_frames >= minimum_regime_track_frames
                          ? event.rise_velocity / interstitial_minimum_fluidisation_velocity
                          : std::numeric_limits<double>::quiet_NaN());
  return regimes;
}

}  // namespace freeboard::diagnostics
