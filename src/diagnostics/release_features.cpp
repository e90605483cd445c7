// ReleaseFeatures: see release_features.hpp.
#include "diagnostics/release_features.hpp"

#include <cmath>
#include <limits>

namespace freeboard::diagnostics {

namespace {

// Normalised Shannon entropy of the release over `n_bins` equal bins on [-1, 1].
double bin_entropy(const ReleaseProfile& profile, int n_bins) {
  const double width = 2.0 / n_bins;
  std::vector<double> masses(static_cast<std::size_t>(n_bins));
  double total = 0.0;
  for (int b = 0; b < n_bins; ++b) {
    masses[std::size_t(b)] = released_between(profile, -1.0 + b * width, -1.0 + (b + 1) * width);
    total += masses[std::size_t(b)];
  }
  if (!(total > 0.0)) return 0.0;
  double entropy = 0.0;
  for (const double mass : masses)
    if (mass > 0.0) entropy -= mass / total * std::log(mass / total);
  return entropy / std::log(double(n_bins));
}

// Interior local maxima of the smoothed release over [-extent, extent] above `floor`.
std::vector<double> smoothed_peaks(const ReleaseProfile& profile, double extent, double sigma, double floor) {
  // sigma/20 resolves a Gaussian peak to 1 % of sigma in position and far better in height.
  const double step = sigma / 20.0;
  const int n = int(std::ceil(2.0 * extent / step));
  std::vector<double> values(std::size_t(n) + 1);
  for (int k = 0; k <= n; ++k) values[std::size_t(k)] = smoothed_release(profile, -extent + k * step, sigma);
  std::vector<double> peaks;
  for (int k = 1; k < n; ++k) {
    const double value = values[std::size_t(k)];
    // ">" before and ">=" after: a flat top counts once, at its left end.
    if (value > values[std::size_t(k) - 1] && value >= values[std::size_t(k) + 1] && value > floor)
      peaks.push_back(-extent + k * step);
  }
  return peaks;
}

}  // namespace

ReleaseFeatures release_features(const ReleaseProfile& profile, const DomeKinematics& kinematics,
                                 const EruptionSettings& settings) {
  ReleaseFeatures features;
  features.apex_velocity_at_peak_release = kinematics.apex_velocity_at_peak_release;
  features.has_pocket = kinematics.has_pocket;
  const double outer = settings.side_band_outer;
  const double total = released_between(profile, -outer, outer);
  features.total_release = total;
  if (!(total > 0.0)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    features.centroid_index = features.central_fraction = features.middle_fraction = features.side_fraction = nan;
    features.entropy = features.asymmetry = features.pre_eruption_fraction = nan;
    return features;
  }
  const double central = settings.central_band, inner = settings.side_band_inner;
  // A band |xi| in (a, b] is two intervals, one each side of the apex.
  auto band = [&](double a, double b) {
    return (released_between(profile, -b, -a) + released_between(profile, a, b)) / total;
  };
  features.centroid_index = absolute_moment_between(profile, -outer, outer) / total;
  features.central_fraction = released_between(profile, -central, central) / total;
  features.middle_fraction = band(central, inner);
  features.side_fraction = band(inner, outer);
  features.entropy = bin_entropy(profile, settings.entropy_bins);
  const double dome_mean = released_between(profile, -1.0, 1.0) / 2.0;
  features.peak_positions =
      smoothed_peaks(profile, outer, settings.smoothing_width, settings.peak_threshold * dome_mean);
  features.asymmetry = (released_between(profile, -outer, 0.0) - released_between(profile, 0.0, outer)) / total;
  features.pre_eruption_fraction = released_between(profile, -outer, outer, ReleasePart::before) / total;
  return features;
}

}  // namespace freeboard::diagnostics
