#include "diagnostics/bubble_frame.hpp"

namespace freeboard::diagnostics {

BubbleFrame measure_bubble_frame(double time, const StaggeredGrid& grid, const CellField& void_fraction,
                                 double threshold, BubbleTracker& tracker) {
  BubbleFrame frame;
  frame.time = time;
  frame.bubbles = find_bubbles(grid, void_fraction, threshold);
  frame.track_ids = tracker.add_frame(time, frame.bubbles);
  frame.surface_heights = bed_surface_heights(grid, void_fraction, threshold);
  return frame;
}

}  // namespace freeboard::diagnostics
