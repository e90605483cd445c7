// Counter-rotating vortex pairs: see vortex_pairs.hpp.
#include "diagnostics/vortex_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "diagnostics/fitted_slope.hpp"

namespace freeboard::diagnostics {

std::vector<VortexPair> find_vortex_pairs(const std::vector<VortexCore>& cores, const PairParameters& parameters) {
  std::vector<std::tuple<double, std::size_t, std::size_t>> candidates;
  for (std::size_t l = 0; l < cores.size(); ++l)
    for (std::size_t r = 0; r < cores.size(); ++r) {
      const VortexCore& left = cores[l];
      const VortexCore& right = cores[r];
      if (left.sense != 1 || right.sense != -1) continue;
      const double separation = right.centre[0] - left.centre[0];
      if (!(separation > 0.0)) continue;
      const double height_ratio = std::fabs(left.centre[1] - right.centre[1]) / separation;
      const double strength = std::fabs(left.circulation) + std::fabs(right.circulation);
      const double imbalance = strength > 0.0 ? std::fabs(left.circulation + right.circulation) / strength : 1.0;
      if (height_ratio > parameters.max_height_difference_ratio || imbalance > parameters.max_circulation_imbalance)
        continue;
      candidates.emplace_back(height_ratio + imbalance, l, r);
    }
  std::sort(candidates.begin(), candidates.end());
  std::vector<bool> is_taken(cores.size(), false);
  std::vector<VortexPair> pairs;
  for (const auto& [cost, l, r] : candidates) {
    if (is_taken[l] || is_taken[r]) continue;
    is_taken[l] = is_taken[r] = true;
    pairs.push_back({l, r});
  }
  return pairs;
}

void VortexPairHistory::add_frame(double time, const std::vector<VortexCore>& cores, const std::vector<int>& track_ids,
                                  const std::vector<VortexPair>& pairs) {
  for (const VortexPair& pair : pairs) {
    const int left_track = track_ids[pair.left], right_track = track_ids[pair.right];
    auto record = std::find_if(m_records.begin(), m_records.end(), [&](const VortexPairRecord& candidate) {
      return candidate.left_track == left_track && candidate.right_track == right_track;
    });
    if (record == m_records.end()) {
      m_records.push_back({int(m_records.size()), left_track, right_track, {}, {}, {}});
      record = m_records.end() - 1;
    }
    const PlaneVector& left = cores[pair.left].centre;
    const PlaneVector& right = cores[pair.right].centre;
    record->times.push_back(time);
    record->separations.push_back(right[0] - left[0]);
    record->midpoints.push_back({0.5 * (left[0] + right[0]), 0.5 * (left[1] + right[1])});
  }
}

double separation_rate(const VortexPairRecord& record) { return fitted_slope(record.times, record.separations); }

PlaneVector midpoint_velocity(const VortexPairRecord& record) {
  PlaneVector velocity{};
  for (std::size_t a = 0; a < 2; ++a) {
    std::vector<double> positions;
    for (const PlaneVector& midpoint : record.midpoints) positions.push_back(midpoint[a]);
    velocity[a] = fitted_slope(record.times, positions);
  }
  return velocity;
}

}  // namespace freeboard::diagnostics
