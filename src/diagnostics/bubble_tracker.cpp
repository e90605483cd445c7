// BubbleTracker: see bubble_tracker.hpp.
#include "diagnostics/bubble_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "diagnostics/fitted_slope.hpp"
#include "diagnostics/greedy_matching.hpp"

namespace freeboard::diagnostics {

BubbleTracker::BubbleTracker(double largest_jump) : m_largest_jump(largest_jump) {}

std::vector<int> BubbleTracker::add_frame(double time, const std::vector<Bubble>& bubbles) {
  std::vector<int> ids(bubbles.size(), -1);
  // Candidate pairs (distance, open track, bubble), closest first; ties by index keep it deterministic.
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t t = 0; t < m_tracks.size(); ++t) {
    if (!m_tracks[t].is_open) continue;
    const Bubble& last = m_tracks[t].states.back();
    for (std::size_t b = 0; b < bubbles.size(); ++b) {
      const Vec3 jump = bubbles[b].centroid - last.centroid;
      const double distance = std::sqrt(dot(jump, jump));
      if (distance <= m_largest_jump * std::max(last.equivalent_diameter, bubbles[b].equivalent_diameter))
        pairs.emplace_back(distance, t, b);
    }
  }
  const GreedyMatching matching = greedy_matching(std::move(pairs), m_tracks.size(), bubbles.size());
  continue_tracks(m_tracks, bubbles, matching, time, ids);
  for (std::size_t t = 0; t < m_tracks.size(); ++t)
    if (!matching.is_track_matched[t]) m_tracks[t].is_open = false;
  for (std::size_t b = 0; b < bubbles.size(); ++b)
    if (!matching.is_object_matched[b]) ids[b] = start_track(m_tracks, time, bubbles[b]);
  return ids;
}

double rise_velocity(const BubbleTrack& track) {
  std::vector<double> heights;
  for (const Bubble& state : track.states) heights.push_back(state.centroid[1]);
  return fitted_slope(track.times, heights);
}

}  // namespace freeboard::diagnostics
