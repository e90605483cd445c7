// Dome: the bed above a bubble that approaches the surface (docs/model.md §21, geometry).
//
// For a closed bubble (a connected region with eps > eps_b, connected_regions.hpp) under the bed
// surface y_s(x) (bubbles.hpp, bed_surface_heights):
//   - the dome columns are the columns the bubble occupies (a connected region's projection on x is
//     one interval);
//   - the roof y_r(x) is where eps, going up from the bubble's highest cell j of the column, falls to
//     eps_b: y_r = y_j + (eps_j - eps_b)/(eps_j - eps_{j+1}) dy, the same linear interpolation as the
//     surface (eps_{j+1} <= eps_b, or that cell would belong to the bubble);
//   - the dome thickness delta(x) = y_s(x) - y_r(x) [m];
//   - the apex x_0 = argmax y_s over the dome columns (the mean x of columns within 1e-9 dy of the
//     maximum, so a flat top is centred), with its column and its height y_s(x_0);
//   - the half-width w = half the lateral extent of the bubble's widest row of cells.
// In 3D the columns are x-columns with the cells of every z; the intended case is the slab (nz = 1).
// Deliberately not here: when the dome erupts and what crosses it (eruption_analysis.hpp).
#pragma once

#include <vector>

#include "core/grid_field.hpp"

namespace freeboard::diagnostics {

struct Dome {
  int first_column = 0, last_column = 0;  // the bubble's columns i, inclusive
  std::vector<double> roof_heights;       // y_r of each dome column [m]
  std::vector<double> thickness;          // delta of each dome column [m]
  double minimum_thickness = 0.0;         // [m]
  double apex_x = 0.0;                    // x_0 [m]
  int apex_column = 0;                    // the column nearest x_0
  double apex_height = 0.0;               // y_s(x_0) [m]
  double half_width = 0.0;                // w [m]
};

// The dome over the bubble made of `cells` (interior cells with void_fraction > void_threshold);
// `surface_heights` holds y_s of every column [m].
Dome measure_dome(const StaggeredGrid& grid, const CellField& void_fraction, double void_threshold,
                  const std::vector<Index3>& cells, const std::vector<double>& surface_heights);

}  // namespace freeboard::diagnostics
