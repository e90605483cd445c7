// ReleaseProfile: the tracer released through the sampling line above a dome, as a function of the
// normalised lateral coordinate xi = (x - x_0)/w (docs/model.md §21, release profile).
//
//   q(xi) = integral over [t_e - tau_1, t_e + tau_2] of eps c rho_g (v - dy_s/dt) dt   [kg/m^2]
//
// taken at y = y_s(x) + h_s and counting only upward flux, split into the part before t_e and the part
// after it. A gas column of width dx covers the xi-interval [(x - dx/2 - x_0)/w, (x + dx/2 - x_0)/w],
// over which q is constant: the profile is piecewise constant, one segment per column, and every
// integral below is exact on it (no binning error however coarse the grid is against the dome). The
// functions integrate over xi, so a segment's release is q times its xi-length; the features are
// ratios of such integrals and so do not depend on the unit. Deliberately not here: where q comes from
// (eruption_analysis.hpp), the features (release_features.hpp).
#pragma once

#include <vector>

namespace freeboard::diagnostics {

struct ReleaseSegment {
  double xi_low = 0.0, xi_high = 0.0;  // the segment [xi_low, xi_high] [-]
  double before = 0.0;                 // q released before t_e [kg/m^2]
  double after = 0.0;                  // q released from t_e on [kg/m^2]
};

struct ReleaseProfile {
  std::vector<ReleaseSegment> segments;  // in increasing xi, not overlapping
};

enum class ReleasePart { before, after, both };

// The integral of q over [low, high] (clipped to the segments) [kg/m^2 x xi].
double released_between(const ReleaseProfile& profile, double low, double high, ReleasePart part = ReleasePart::both);

// The integral of |xi| q over [low, high], the numerator of the release-centroid index R.
double absolute_moment_between(const ReleaseProfile& profile, double low, double high);

// q smoothed with a Gaussian of width sigma, at xi: the sum over segments of
// q [Phi((xi - xi_low)/sigma) - Phi((xi - xi_high)/sigma)], Phi the standard normal distribution.
double smoothed_release(const ReleaseProfile& profile, double xi, double sigma);

}  // namespace freeboard::diagnostics
