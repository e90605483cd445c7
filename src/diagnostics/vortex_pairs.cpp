// Counter-rotating vortex pairs: see vortex_pairs.hpp.
#include "diagnostics/vortex_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "diagnostics/fitted_slope.hpp"

namespace freeboard::diagnostics {

namespace {

// The slope of value(k) over the record's times for frames first..last, clamped to the record.
template <class Value>
double fitted_rate(const VortexPairRecord& record, std::size_t first, std::size_t last, Value&& value) {
  std::vector<double> times, values;
  for (std::size_t k = first; k <= last && k < record.n_frames(); ++k) {
    times.push_back(record.times[k]);
    values.push_back(value(k));
  }
  return fitted_slope(times, values);
}

}  // namespace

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
      m_records.push_back({int(m_records.size()), left_track, right_track, {}, {}, {}, {}, {}});
      record = m_records.end() - 1;
    }
    record->times.push_back(time);
    record->left_centres.push_back(cores[pair.left].centre);
    record->right_centres.push_back(cores[pair.right].centre);
    record->left_circulations.push_back(cores[pair.left].circulation);
    record->right_circulations.push_back(cores[pair.right].circulation);
  }
}

double separation_rate(const VortexPairRecord& record, std::size_t first, std::size_t last) {
  return fitted_rate(record, first, last, [&](std::size_t k) { return record.separation(k); });
}

PlaneVector midpoint_velocity(const VortexPairRecord& record, std::size_t first, std::size_t last) {
  PlaneVector velocity{};
  for (std::size_t a = 0; a < 2; ++a)
    velocity[a] = fitted_rate(record, first, last, [&](std::size_t k) { return record.midpoint(k)[a]; });
  return velocity;
}

}  // namespace freeboard::diagnostics
