// VortexTracker: see vortex_tracker.hpp.
#include "diagnostics/vortex_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "diagnostics/greedy_matching.hpp"

namespace freeboard::diagnostics {

namespace {

// |ln(a / b)| of two circulations; a zero one makes any jump infinitely dear but still allowed.
double strength_jump(double a, double b) {
  const double tiny = std::numeric_limits<double>::min();
  return std::fabs(std::log(std::max(std::fabs(a), tiny) / std::max(std::fabs(b), tiny)));
}

}  // namespace

VortexTracker::VortexTracker(TrackingParameters parameters) : m_parameters(parameters) {}

std::vector<int> VortexTracker::add_frame(double time, const std::vector<VortexCore>& cores, double cell_size) {
  std::vector<int> ids(cores.size(), -1);
  // Candidate (cost, open track, core), cheapest first; ties by index keep it deterministic.
  std::vector<std::tuple<double, std::size_t, std::size_t>> candidates;
  for (std::size_t t = 0; t < m_tracks.size(); ++t) {
    const VortexTrack& track = m_tracks[t];
    if (!track.is_open) continue;
    const VortexCore& last = track.states.back();
    const double elapsed = time - track.times.back();
    const double drift = std::hypot(last.velocity[0], last.velocity[1]) * elapsed;
    const double search_radius = std::max(last.equivalent_radius, drift) + m_parameters.search_margin_cells * cell_size;
    for (std::size_t c = 0; c < cores.size(); ++c) {
      if (cores[c].sense != track.sense) continue;
      const double distance = std::hypot(cores[c].centre[0] - (last.centre[0] + last.velocity[0] * elapsed),
                                         cores[c].centre[1] - (last.centre[1] + last.velocity[1] * elapsed));
      if (distance > search_radius) continue;
      const double cost = distance / search_radius +
                          m_parameters.strength_weight * strength_jump(cores[c].circulation, last.circulation);
      candidates.emplace_back(cost, t, c);
    }
  }
  const GreedyMatching matching = greedy_matching(std::move(candidates), m_tracks.size(), cores.size());
  continue_tracks(m_tracks, cores, matching, time, ids);
  for (const auto& [t, c] : matching.pairs) m_tracks[t].missed_frames = 0;
  for (std::size_t t = 0; t < matching.is_track_matched.size(); ++t) {
    VortexTrack& track = m_tracks[t];
    if (!track.is_open || matching.is_track_matched[t]) continue;
    track.missed_frames += 1;
    if (track.missed_frames > m_parameters.max_missed_frames) track.is_open = false;
  }
  for (std::size_t c = 0; c < cores.size(); ++c) {
    if (matching.is_object_matched[c]) continue;
    ids[c] = start_track(m_tracks, time, cores[c]);
    m_tracks.back().sense = cores[c].sense;
  }
  return ids;
}

double mean_circulation(const VortexTrack& track) {
  double sum = 0.0;
  for (const VortexCore& state : track.states) sum += state.circulation;
  return track.states.empty() ? 0.0 : sum / double(track.states.size());
}

}  // namespace freeboard::diagnostics
