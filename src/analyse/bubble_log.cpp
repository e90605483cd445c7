#include "analyse/bubble_log.hpp"

#include <algorithm>

namespace freeboard::analyse {

void append_bubble_frame(std::ostream& bubbles_log, std::ostream& surface_log, const diagnostics::BubbleFrame& frame) {
  for (std::size_t b = 0; b < frame.bubbles.size(); ++b) {
    const diagnostics::Bubble& bubble = frame.bubbles[b];
    const io::LogValue row[] = {frame.time,         double(frame.track_ids[b]), double(bubble.n_cells),
                                bubble.area,        bubble.equivalent_diameter, bubble.centroid[0],
                                bubble.centroid[1], bubble.centroid[2],         bubble.lowest,
                                bubble.highest};
    bubbles_log << io::csv_row(bubbles_log_columns, row);
  }
  double mean = 0.0, lowest = frame.surface_heights.front(), highest = lowest;
  for (const double height : frame.surface_heights) {
    mean += height / double(frame.surface_heights.size());
    lowest = std::min(lowest, height);
    highest = std::max(highest, height);
  }
  const io::LogValue row[] = {frame.time, double(frame.bubbles.size()), mean, lowest, highest};
  surface_log << io::csv_row(bed_surface_log_columns, row);
}

}  // namespace freeboard::analyse
