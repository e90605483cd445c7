// Release-class frequencies of a run with binomial 95 % confidence intervals (docs/model.md §21,
// frequencies), and the bubble regime alpha beside them.
//
// For k eruptions of a class out of n, the Wilson (1927) score interval at z = 1.959964 (95 %):
//   centre = (p + z^2/(2n)) / (1 + z^2/n),  half-width = z/(1 + z^2/n) sqrt(p(1 - p)/n + z^2/(4n^2)),
// p = k/n. Unlike the normal approximation it stays inside [0, 1] and is honest for the small n and
// the k = 0 or k = n that a few dozen eruptions give. alpha = u_b/u_i compares the bubble rise velocity
// with the interstitial gas velocity at minimum fluidisation: alpha < 1 is a slow, cloudless bubble
// through which the gas flows (the 1.2 mm beads of the reference bed), alpha > 1 a fast bubble with a
// cloud (Hartung's 150-250 um ballotini); class frequencies compare only at like alpha.
#pragma once

#include <array>
#include <vector>

#include "diagnostics/eruption_event.hpp"

namespace freeboard::diagnostics {

struct ProportionInterval {
  double lower = 0.0, upper = 0.0;  // [-]
};

// The Wilson score interval of k successes in n trials (n > 0) at normal quantile z.
ProportionInterval wilson_interval(int k, int n, double z = 1.959964);

struct ClassFrequency {
  ReleaseClass release_class = ReleaseClass::no_release;
  int count = 0;
  double fraction = 0.0;        // count / n [-]; NaN without eruptions
  ProportionInterval interval;  // 95 %; NaN without eruptions
};

// One entry per class (in enum order), over all `events`.
std::vector<ClassFrequency> class_frequencies(const std::vector<EruptionEvent>& events);

// Fewer centroids than this give no rise velocity worth a regime: a bubble the tracker first saw just
// before it erupted (one frame: slope 0) or a track that jumped between two bubbles (two frames).
inline constexpr int minimum_regime_track_frames = 3;

// alpha = u_b / u_i of each event; NaN when u_i <= 0 (unknown) or the track has fewer than
// minimum_regime_track_frames frames.
std::vector<double> bubble_regimes(const std::vector<EruptionEvent>& events,
                                   double interstitial_minimum_fluidisation_velocity);

}  // namespace freeboard::diagnostics
