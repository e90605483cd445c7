// ReleaseFeatures: the dimensionless features of one eruption's release profile (docs/model.md §21, features),
// a pure function of the profile q(xi) (release_profile.hpp) and the dome kinematics, so that they can
// be checked on synthetic profiles.
//
// With Q(a, b) the integral of q over [a, b] and X = side_band_outer (1.5):
//   release-centroid index  R = int |xi| q dxi / Q(-X, X)  over |xi| <= X   (a delta at the apex: 0;
//                           uniform on [-1, 1]: 1/2; release at the margins: 1 or more)
//   band fractions          F_c = Q(|xi| <= 0.33)/Q, F_m = Q(0.33 < |xi| <= 0.67)/Q, F_s = Q(0.67 < |xi| <= X)/Q
//   uniformity              H = -sum p_i ln p_i / ln N, p_i the share of N = 12 equal bins on [-1, 1]
//   modality                the peaks of q smoothed with a Gaussian of sigma = 0.1 (interior local
//                           maxima on a grid of sigma/20 over [-X, X]) above 1.5 x the mean of q on the
//                           dome, Q(-1, 1)/2
//   asymmetry               A = (Q(-X, 0) - Q(0, X)) / Q(-X, X)  (positive: more on the left, x < x_0)
//   pre-eruption fraction   F_pre = Q_before(-X, X) / Q(-X, X)
// and, passed through, the apex velocity at the time of peak release (the dome shell's vertical particle
// velocity, or dy_s/dt(x_0) for frames without particle velocities: eruption_analysis.hpp) and the pocket test.
// Every number (0.33, 0.67, X, N, sigma, 1.5) comes from EruptionSettings. Without any release
// (Q = 0) the ratios are NaN and the eruption is classed "no-release" (release_class.hpp).
#pragma once

#include <vector>

#include "diagnostics/eruption_settings.hpp"
#include "diagnostics/release_profile.hpp"

namespace freeboard::diagnostics {

// What the field-based part of the analysis measured around the eruption.
struct DomeKinematics {
  double apex_velocity_at_peak_release = 0.0;  // the dome's vertical velocity when the release rate peaks [m/s]
  bool has_pocket = false;                     // a compact tracer blob above the apex after t_e
};

struct ReleaseFeatures {
  double total_release = 0.0;                  // Q(-X, X) [kg/m^2 x xi]
  double centroid_index = 0.0;                 // R [-]
  double central_fraction = 0.0;               // F_c [-]
  double middle_fraction = 0.0;                // F_m [-]
  double side_fraction = 0.0;                  // F_s [-]
  double entropy = 0.0;                        // H [-]
  std::vector<double> peak_positions;          // xi of the counted peaks, increasing
  double asymmetry = 0.0;                      // A [-]
  double pre_eruption_fraction = 0.0;          // F_pre [-]
  double apex_velocity_at_peak_release = 0.0;  // [m/s]
  bool has_pocket = false;
  int n_peaks() const { return int(peak_positions.size()); }
};

ReleaseFeatures release_features(const ReleaseProfile& profile, const DomeKinematics& kinematics,
                                 const EruptionSettings& settings);

}  // namespace freeboard::diagnostics
