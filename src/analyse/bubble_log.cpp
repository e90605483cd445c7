#include "analyse/bubble_log.hpp"

#include <algorithm>
#include <cstdio>

namespace freeboard::analyse {

void append_bubble_frame(std::ostream& bubbles_log, std::ostream& surface_log, const diagnostics::BubbleFrame& frame) {
  char line[512];
  for (std::size_t b = 0; b < frame.bubbles.size(); ++b) {
    const diagnostics::Bubble& bubble = frame.bubbles[b];
    std::snprintf(line, sizeof(line), "%.17g,%d,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", frame.time, frame.track_ids[b],
                  bubble.n_cells, bubble.area, bubble.equivalent_diameter, bubble.centroid[0], bubble.centroid[1],
                  bubble.centroid[2], bubble.lowest, bubble.highest);
    bubbles_log << line;
  }
  double mean = 0.0, lowest = frame.surface_heights.front(), highest = lowest;
  for (const double height : frame.surface_heights) {
    mean += height / double(frame.surface_heights.size());
    lowest = std::min(lowest, height);
    highest = std::max(highest, height);
  }
  std::snprintf(line, sizeof(line), "%.17g,%zu,%.9g,%.9g,%.9g\n", frame.time, frame.bubbles.size(), mean, lowest, highest);
  surface_log << line;
}

}  // namespace freeboard::analyse
