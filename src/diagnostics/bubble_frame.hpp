// BubbleFrame: the bubble diagnostics of one instant, as the run (on the fly) and `freeboard analyse`
// (from saved snapshots) both take them.
//
// A frame holds the bubbles of the void fraction (bubbles.hpp: connected cells above the threshold,
// closed to the freeboard), the track each one continues (bubble_tracker.hpp, which the frame advances)
// and the bed-surface height y_s of every column. One function, so that the two routes give the same
// frame from the same field. Knows no files (analyse/bubble_log.hpp writes them).
#pragma once

#include <vector>

#include "diagnostics/bubble_tracker.hpp"
#include "diagnostics/bubbles.hpp"

namespace freeboard::diagnostics {

struct BubbleFrame {
  double time = 0.0;  // [s]
  std::vector<Bubble> bubbles;
  std::vector<int> track_ids;
  std::vector<double> surface_heights;  // [m], one per column
};

// Finds the bubbles of `void_fraction` at `time` [s], adds them to `tracker` and measures the surface.
BubbleFrame measure_bubble_frame(double time, const StaggeredGrid& grid, const CellField& void_fraction,
                                 double threshold, BubbleTracker& tracker);

}  // namespace freeboard::diagnostics
