// Connected regions of a cell field above a threshold: the flood fill behind bubbles, domes and tracer
// pockets.
//
// A region is a maximal set of interior cells with value > threshold that connect through faces (4
// neighbours in a slab, 6 in 3D). Regions come in the order of their first cell in for_each_interior
// order (x fastest, then y, then z), so the lowest region first; each knows whether it reaches the top
// row of the domain (j = ny - 1), the mark of the freeboard. Deliberately not here: what a region means
// (bubbles.hpp: closed void regions are bubbles; tracer_pocket.hpp: a compact tracer blob).
#pragma once

#include <vector>

#include "core/grid_field.hpp"

namespace freeboard::diagnostics {

struct CellRegion {
  std::vector<Index3> cells;  // in flood-fill order, the seed (the region's first cell) first
  bool reaches_top = false;   // a cell in the top row of the domain
};

// The regions of interior cells of `field` with value > `threshold`.
std::vector<CellRegion> connected_regions(const StaggeredGrid& grid, const CellField& field, double threshold);

// The region of every interior cell (StaggeredGrid::linear_index), -1 for a cell in none.
std::vector<int> region_labels(const StaggeredGrid& grid, const std::vector<CellRegion>& regions);

}  // namespace freeboard::diagnostics
