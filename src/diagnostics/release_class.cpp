// ReleaseClass: see release_class.hpp.
#include "diagnostics/release_class.hpp"

#include <algorithm>
#include <cmath>

namespace freeboard::diagnostics {

ReleaseClass classify_release(const ReleaseFeatures& features, const EruptionSettings& settings) {
  if (!(features.total_release > 0.0)) return ReleaseClass::no_release;
  const double R = features.centroid_index;
  const std::vector<double>& peaks = features.peak_positions;
  if (R < settings.pocket_centroid && features.has_pocket &&
      features.central_fraction >= settings.pocket_central_fraction)
    return ReleaseClass::nose_pocket;
  if (R < settings.central_centroid && peaks.size() == 1 && std::abs(peaks[0]) < settings.apex_peak_offset)
    return ReleaseClass::apex_biased;
  if (std::abs(features.asymmetry) >= settings.flank_asymmetry && R >= settings.central_centroid)
    return ReleaseClass::flank;
  if (R >= settings.central_centroid && R <= settings.lateral_centroid &&
      features.entropy >= settings.homogeneous_entropy)
    return ReleaseClass::homogeneous;
  const bool is_bimodal_at_sides = peaks.size() == 2 && std::all_of(peaks.begin(), peaks.end(), [&](double xi) {
                                     return std::abs(xi) >= settings.side_peak_offset;
                                   });
  if (R > settings.lateral_centroid && is_bimodal_at_sides && features.apex_velocity_at_peak_release < 0.0)
    return ReleaseClass::side_collapse;
  return ReleaseClass::intermediate;
}

}  // namespace freeboard::diagnostics
