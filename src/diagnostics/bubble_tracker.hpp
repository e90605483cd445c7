// BubbleTracker: bubbles followed from frame to frame, for rise velocities, lifetimes and frequencies.
//
// Each frame's bubbles (diagnostics/bubbles.hpp) are matched to the open tracks of the previous frame,
// closest centroids first: a bubble continues a track when its centroid lies within
// `largest_jump` x the larger of the two equivalent diameters of the track's last position. A bubble
// that continues no track starts one (born at the orifice, or split off); a track that no bubble
// continues ends (erupted into the freeboard, or merged). A track's rise velocity is the least-squares
// slope of its centroid height over time. Deliberately not here: which tracks are "orifice bubbles" (the
// caller chooses by the birth height) and files.
#pragma once

#include <vector>

#include "diagnostics/bubbles.hpp"

namespace freeboard::diagnostics {

struct BubbleTrack {
  int id = 0;
  std::vector<double> times;   // [s]
  std::vector<Bubble> states;  // the bubble at each time
  bool is_open = true;         // continued in the latest frame
};

class BubbleTracker {
 public:
  explicit BubbleTracker(double largest_jump = 1.0);

  // Matches `bubbles` to the open tracks; returns the track id of each bubble, in order.
  std::vector<int> add_frame(double time, const std::vector<Bubble>& bubbles);
  const std::vector<BubbleTrack>& tracks() const { return m_tracks; }
  // Replaces the tracks by checkpointed ones (ids must be their positions).
  void restore(std::vector<BubbleTrack> tracks) { m_tracks = std::move(tracks); }

 private:
  double m_largest_jump;
  std::vector<BubbleTrack> m_tracks;
};

// Least-squares slope of the centroid height over time [m/s]; 0 for a track seen once.
double rise_velocity(const BubbleTrack& track);

}  // namespace freeboard::diagnostics
