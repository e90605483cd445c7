// Bubbles and the bed surface in a void-fraction field (docs/model.md §20; the reference paper's Figs. 3-4).
//
// A bubble is a connected region of cells with eps > threshold (0.8 by default) that does not reach the
// top of the domain: a region open to the freeboard is the freeboard itself, and a bubble that joins it
// has erupted. Cells connect through faces (4 neighbours in a slab, 6 in 3D). Per bubble: the number of
// cells, the area A (slab: the cells' x-y area; 3D: the volume V, with the equivalent diameter of a
// sphere), the equivalent diameter D = sqrt(4A/pi) (of a circle, in a slab), the centroid and the lowest
// and highest cell centre. The bed surface y_s(x) of a column is where eps, going down from the top,
// first falls to the threshold: linear interpolation between the cell centres on either side (averaged
// over the thickness in 3D). The flood fill is connected_regions.hpp's. Deliberately not here: tracking in
// time (bubble_tracker.hpp), files.
#pragma once

#include <vector>

#include "core/grid_field.hpp"
#include "diagnostics/connected_regions.hpp"

namespace freeboard::diagnostics {

struct Bubble {
  int n_cells = 0;
  double area = 0.0;                   // [m^2] in a slab (x-y), [m^3] (volume) in 3D
  double equivalent_diameter = 0.0;    // [m]
  Vec3 centroid;                       // [m]
  double lowest = 0.0, highest = 0.0;  // cell-centre heights [m]
};

// The bubble a closed void region makes: its size, centroid and height range.
Bubble bubble_of(const StaggeredGrid& grid, const CellRegion& region);

// The bubbles of `void_fraction` (interior cells), in order of their lowest cell (x fastest).
std::vector<Bubble> find_bubbles(const StaggeredGrid& grid, const CellField& void_fraction, double threshold = 0.8);

// y_s of every column i (nx values) [m]; the bottom of the domain for a column without a dense cell.
std::vector<double> bed_surface_heights(const StaggeredGrid& grid, const CellField& void_fraction,
                                        double threshold = 0.8);

}  // namespace freeboard::diagnostics
