// Release features and classes on synthetic release profiles built to be each class: a central
// pocket, an apex-biased peak, uniform release, a one-sided flank, two side lobes on a collapsing dome
// and an intermediate case; the features against their analytic values; the thresholds from the
// settings; the Wilson intervals against their closed forms.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "diagnostics/release_class.hpp"
#include "diagnostics/release_features.hpp"
#include "diagnostics/release_frequencies.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using namespace freeboard::diagnostics;
using freeboard::testing::approx;

namespace {

// q(xi) on segments of width `width` over [-1.5, 1.5], each at the value of `q` at its midpoint;
// `pre_fraction` of it released before t_e.
ReleaseProfile sampled_profile(const std::function<double(double)>& q, double width = 0.01, double pre_fraction = 0.0) {
  ReleaseProfile profile;
  const int n = int(std::lround(3.0 / width));
  for (int s = 0; s < n; ++s) {
    const double low = -1.5 + s * width, high = low + width, value = q(0.5 * (low + high));
    profile.segments.push_back({low, high, pre_fraction * value, (1.0 - pre_fraction) * value});
  }
  return profile;
}

// A profile of a few exact pieces (xi_low, xi_high, q), all released after t_e.
ReleaseProfile piecewise_profile(const std::vector<std::array<double, 3>>& pieces) {
  ReleaseProfile profile;
  for (const auto& piece : pieces) profile.segments.push_back({piece[0], piece[1], 0.0, piece[2]});
  return profile;
}

const EruptionSettings defaults;

ReleaseClass classify(const ReleaseProfile& profile, DomeKinematics kinematics = {},
                      const EruptionSettings& settings = defaults) {
  return classify_release(release_features(profile, kinematics, settings), settings);
}

}  // namespace

TEST_CASE("eruptions: uniform release on [-1, 1] has R = 1/2, H = 1, A = 0, no peak and is homogeneous (P3)",
          "[unit][diagnostics]") {
  const ReleaseProfile profile = sampled_profile([](double xi) { return std::abs(xi) < 1.0 ? 2.0 : 0.0; }, 0.05, 0.7);
  const ReleaseFeatures features = release_features(profile, {}, defaults);
  // The segments tile [-1, 1] exactly and every integral is exact on them: round-off only.
  CHECK(features.centroid_index == approx(0.5, 1e-12, 0.0));
  CHECK(features.entropy == approx(1.0, 1e-12, 0.0));
  CHECK(features.asymmetry == approx(0.0, 1e-12, 0.0));
  CHECK(features.central_fraction == approx(0.33, 1e-12, 0.0));
  CHECK(features.middle_fraction == approx(0.34, 1e-12, 0.0));
  CHECK(features.side_fraction == approx(0.33, 1e-12, 0.0));
  CHECK(features.pre_eruption_fraction == approx(0.7, 1e-12, 0.0));
  // The smoothed plateau is at most the plateau itself, below 1.5 x its mean.
  CHECK(features.n_peaks() == 0);
  CHECK(classify(profile) == ReleaseClass::homogeneous);
  // The same profile fails P3 once the entropy bar is above 1.
  EruptionSettings strict = defaults;
  strict.homogeneous_entropy = 1.01;
  CHECK(classify(profile, {}, strict) == ReleaseClass::intermediate);
}

TEST_CASE("eruptions: a delta at the apex has R = 0, one central peak, and is a nose pocket only with a pocket",
          "[unit][diagnostics]") {
  const double half = 0.005;
  const ReleaseProfile profile = piecewise_profile({{-1.5, -half, 0.0}, {-half, half, 100.0}, {half, 1.5, 0.0}});
  const ReleaseFeatures features = release_features(profile, {}, defaults);
  // The mean |xi| over [-a, a] is a/2: R = 0.0025, zero as the width vanishes; round-off only.
  CHECK(features.centroid_index == approx(half / 2.0, 1e-14, 0.0));
  CHECK(features.central_fraction == approx(1.0, 1e-12, 0.0));
  REQUIRE(features.n_peaks() == 1);
  // The peak is found on a grid of sigma/20 = 0.005.
  CHECK(features.peak_positions[0] == approx(0.0, 0.0026, 0.0));
  CHECK(classify(profile, {.apex_velocity_at_peak_release = 0.1, .has_pocket = true}) == ReleaseClass::nose_pocket);
  CHECK(classify(profile, {.apex_velocity_at_peak_release = 0.1, .has_pocket = false}) == ReleaseClass::apex_biased);
}

TEST_CASE("eruptions: an apex-biased Gaussian release has the Gaussian's R and F_c and is P2 without a pocket",
          "[unit][diagnostics]") {
  const double width = 0.25;
  const ReleaseProfile profile = sampled_profile([&](double xi) { return std::exp(-xi * xi / (2 * width * width)); });
  const ReleaseFeatures features = release_features(profile, {}, defaults);
  // Analytic: mean |xi| = s sqrt(2/pi), F_c = erf(0.33/(s sqrt 2)); the cut at 6 s is below 1e-8 and the
  // midpoint rule on 0.01-wide segments is good to about 1e-5.
  CHECK(features.centroid_index == approx(width * std::sqrt(2.0 / std::numbers::pi), 1e-4, 0.0));
  CHECK(features.central_fraction == approx(std::erf(0.33 / (width * std::sqrt(2.0))), 1e-4, 0.0));
  REQUIRE(features.n_peaks() == 1);
  CHECK(std::abs(features.peak_positions[0]) < 0.01);
  CHECK(classify(profile) == ReleaseClass::apex_biased);
  // A narrower central puff with a pocket above it is P1; with R above the pocket limit it is not.
  const ReleaseProfile puff = sampled_profile([](double xi) { return std::exp(-xi * xi / (2 * 0.1 * 0.1)); });
  CHECK(classify(puff, {.apex_velocity_at_peak_release = 0.0, .has_pocket = true}) == ReleaseClass::nose_pocket);
  EruptionSettings tight = defaults;
  tight.pocket_centroid = 0.05;  // R of the puff is 0.1 sqrt(2/pi) = 0.080
  CHECK(classify(puff, {.apex_velocity_at_peak_release = 0.0, .has_pocket = true}, tight) == ReleaseClass::apex_biased);
}

TEST_CASE("eruptions: a one-sided flank release has A = -1 and R = 0.7 and is flank release (P4)",
          "[unit][diagnostics]") {
  const ReleaseProfile profile = piecewise_profile({{-1.5, 0.2, 0.0}, {0.2, 1.2, 3.0}, {1.2, 1.5, 0.0}});
  const ReleaseFeatures features = release_features(profile, {}, defaults);
  // All of it at xi > 0 (right of the apex); mean |xi| of [0.2, 1.2] = 0.7; F_s = (1.2 - 0.67)/1; exact pieces.
  CHECK(features.asymmetry == approx(-1.0, 1e-12, 0.0));
  CHECK(features.centroid_index == approx(0.7, 1e-12, 0.0));
  CHECK(features.side_fraction == approx(0.53, 1e-12, 0.0));
  CHECK(classify(profile) == ReleaseClass::flank);
  // The same on the left side: A = +1.
  const ReleaseProfile mirrored = piecewise_profile({{-1.5, -1.2, 0.0}, {-1.2, -0.2, 3.0}, {-0.2, 1.5, 0.0}});
  CHECK(release_features(mirrored, {}, defaults).asymmetry == approx(1.0, 1e-12, 0.0));
  CHECK(classify(mirrored) == ReleaseClass::flank);
}

TEST_CASE("eruptions: two symmetric side lobes have A = 0 and two peaks, and are P5 only on a collapsing dome",
          "[unit][diagnostics]") {
  const ReleaseProfile profile =
      piecewise_profile({{-1.5, -1.1, 0.0}, {-1.1, -0.8, 1.0}, {-0.8, 0.8, 0.0}, {0.8, 1.1, 1.0}, {1.1, 1.5, 0.0}});
  const ReleaseFeatures features = release_features(profile, {}, defaults);
  CHECK(features.asymmetry == approx(0.0, 1e-12, 0.0));
  // Mean |xi| over [0.8, 1.1] = 0.95, exact.
  CHECK(features.centroid_index == approx(0.95, 1e-12, 0.0));
  REQUIRE(features.n_peaks() == 2);
  // The lobe centres, on the peak grid of 0.005.
  CHECK(features.peak_positions[0] == approx(-0.95, 0.0026, 0.0));
  CHECK(features.peak_positions[1] == approx(0.95, 0.0026, 0.0));
  CHECK(classify(profile, {.apex_velocity_at_peak_release = -0.05, .has_pocket = false}) ==
        ReleaseClass::side_collapse);
  // R > 0.6 without collapse is left unclassified.
  CHECK(classify(profile, {.apex_velocity_at_peak_release = 0.05, .has_pocket = false}) == ReleaseClass::intermediate);
}

TEST_CASE("eruptions: lobes at |xi| = 0.5 are intermediate: R = 0.5 but H = ln 4 / ln 12", "[unit][diagnostics]") {
  const ReleaseProfile profile =
      piecewise_profile({{-1.5, -0.6, 0.0}, {-0.6, -0.4, 1.0}, {-0.4, 0.4, 0.0}, {0.4, 0.6, 1.0}, {0.6, 1.5, 0.0}});
  const ReleaseFeatures features = release_features(profile, {}, defaults);
  CHECK(features.centroid_index == approx(0.5, 1e-12, 0.0));
  // Each lobe splits evenly over two bins of width 1/6 (edges at 1/3, 1/2, 2/3): four equal shares.
  CHECK(features.entropy == approx(std::log(4.0) / std::log(12.0), 1e-12, 0.0));
  CHECK(classify(profile) == ReleaseClass::intermediate);
  // With 6 bins each lobe fills one bin: two equal shares.
  EruptionSettings coarse = defaults;
  coarse.entropy_bins = 6;
  CHECK(release_features(profile, {}, coarse).entropy == approx(std::log(2.0) / std::log(6.0), 1e-12, 0.0));
}

TEST_CASE("eruptions: a peak counts only above the peak threshold times the dome mean", "[unit][diagnostics]") {
  // Uniform 1 on [-1, 1] plus a bump h on [0.4, 0.6]: smoothed top 1 + h (Phi(1) - Phi(-1)) against
  // 1.5 (1 + 0.1 h), which it passes for h > 0.9386.
  auto with_bump = [](double h) {
    return piecewise_profile(
        {{-1.5, -1.0, 0.0}, {-1.0, 0.4, 1.0}, {0.4, 0.6, 1.0 + h}, {0.6, 1.0, 1.0}, {1.0, 1.5, 0.0}});
  };
  CHECK(release_features(with_bump(0.90), {}, defaults).n_peaks() == 0);
  CHECK(release_features(with_bump(1.00), {}, defaults).n_peaks() == 1);
  EruptionSettings lower = defaults;
  lower.peak_threshold = 1.2;
  CHECK(release_features(with_bump(0.90), {}, lower).n_peaks() == 1);
  EruptionSettings wider = defaults;
  wider.smoothing_width = 0.3;  // the bump smeared: 1 + h (Phi(1/3) - Phi(-1/3)) = 1.26 for h = 1
  CHECK(release_features(with_bump(1.00), {}, wider).n_peaks() == 0);
}

TEST_CASE("eruptions: without any release the features are NaN and the class is no-release", "[unit][diagnostics]") {
  const ReleaseProfile profile = piecewise_profile({{-1.5, 1.5, 0.0}});
  const ReleaseFeatures features = release_features(profile, {}, defaults);
  CHECK(std::isnan(features.centroid_index));
  CHECK(classify(profile) == ReleaseClass::no_release);
}

TEST_CASE("eruptions: Wilson intervals and class frequencies", "[unit][diagnostics]") {
  // Closed forms: 0 of 10 gives [0, z^2/(n + z^2)] = [0, 0.27753]; 5 of 10 gives 0.5 -+ 0.26340.
  const double z2 = 1.959964 * 1.959964;
  // The bounds at k = 0 and k = n are exact, not round-off (the formula gives 5.6e-17 for 0 of 3).
  CHECK(wilson_interval(0, 10).lower == 0.0);
  CHECK(wilson_interval(0, 3).lower == 0.0);
  CHECK(wilson_interval(3, 3).upper == 1.0);
  CHECK(wilson_interval(0, 10).upper == approx(z2 / (10 + z2), 1e-12, 0.0));
  CHECK(wilson_interval(5, 10).lower == approx(0.23659, 1e-5, 0.0));  // the tabulated value, 5 digits
  CHECK(wilson_interval(5, 10).upper == approx(0.76341, 1e-5, 0.0));
  CHECK(wilson_interval(10, 10).lower == approx(10 / (10 + z2), 1e-12, 0.0));
  std::vector<EruptionEvent> events(4);
  events[0].release_class = events[1].release_class = events[2].release_class = ReleaseClass::homogeneous;
  events[3].release_class = ReleaseClass::flank;
  const std::vector<ClassFrequency> frequencies = class_frequencies(events);
  REQUIRE(frequencies.size() == std::size_t(n_release_classes));
  CHECK(frequencies[int(ReleaseClass::homogeneous)].count == 3);
  CHECK(frequencies[int(ReleaseClass::homogeneous)].fraction == approx(0.75, 1e-15, 0.0));
  CHECK(frequencies[int(ReleaseClass::flank)].count == 1);
  CHECK(frequencies[int(ReleaseClass::nose_pocket)].count == 0);
  CHECK(frequencies[int(ReleaseClass::homogeneous)].interval.lower < 0.75);
  events[0].rise_velocity = 0.55;
  events[0].track_frames = minimum_regime_track_frames;
  // The reference bed: u_b = 0.55 m/s over u_i = 1.68 m/s is alpha = 0.33 (slow bubble).
  CHECK(bubble_regimes(events, 1.68)[0] == approx(0.55 / 1.68, 1e-15, 0.0));
  CHECK(std::isnan(bubble_regimes(events, 0.0)[0]));
  // A track of two frames has no regime, whatever its slope.
  events[0].track_frames = minimum_regime_track_frames - 1;
  CHECK(std::isnan(bubble_regimes(events, 1.68)[0]));
}
