// The pocket test: see tracer_pocket.hpp.
#include "diagnostics/tracer_pocket.hpp"

#include <algorithm>
#include <cmath>

#include "diagnostics/connected_regions.hpp"

namespace freeboard::diagnostics {

bool has_tracer_pocket(const StaggeredGrid& grid, const CellField& tracer, double tracer_threshold,
                       const PocketFrame& dome, const EruptionSettings& settings) {
  if (!(tracer_threshold > 0.0) || !(dome.half_width > 0.0)) return false;
  for (const CellRegion& blob : connected_regions(grid, tracer, tracer_threshold)) {
    Index3 low = blob.cells.front(), high = blob.cells.front();
    Vec3 centroid;
    for (const Index3& cell : blob.cells) {
      for (int a = 0; a < 3; ++a) {
        low[a] = std::min(low[a], cell[a]);
        high[a] = std::max(high[a], cell[a]);
      }
      const Vec3 centre = grid.cell_centre(cell);
      for (int a = 0; a < 3; ++a) centroid[a] += centre[a] / double(blob.cells.size());
    }
    const double width = (high[0] - low[0] + 1) * grid.spacing[0], height = (high[1] - low[1] + 1) * grid.spacing[1];
    const double aspect = height / width;
    const double xi = (centroid[0] - dome.apex_x) / dome.half_width;
    if (aspect >= settings.pocket_aspect_min && aspect <= settings.pocket_aspect_max &&
        std::abs(xi) < settings.pocket_offset &&
        centroid[1] >= dome.apex_height + settings.pocket_rise * dome.half_width)
      return true;
  }
  return false;
}

}  // namespace freeboard::diagnostics
