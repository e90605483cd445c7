// StaggeredGrid: the geometry of a uniform MAC (marker-and-cell) grid of nx x ny x nz cells.
//
// Scalars (pressure, density, void fraction) live at cell centres, the velocity component along an axis
// lives on the faces normal to that axis (Harlow & Welch 1965; docs/model.md §11). Indices are integer
// triples: cell (i, j, k) spans [origin + (i, j, k) * spacing, origin + (i+1, j+1, k+1) * spacing]; face
// I of axis a lies between cell I - e_a (below) and cell I (above), so faces along a run from 0 (the low
// boundary) to n_a (the high boundary). nz = 1 is the pseudo-2D slab: one cell through the thickness,
// whose depth is the slab thickness. This file knows geometry only, not what is stored on it.
#pragma once

#include <array>

#include "core/axis.hpp"
#include "core/vec3.hpp"

namespace freeboard {

using Index3 = std::array<int, 3>;

// `index` moved by `steps` along `axis`.
constexpr Index3 shifted(Index3 index, Axis axis, int steps) {
  index[freeboard::index(axis)] += steps;
  return index;
}

struct StaggeredGrid {
  Index3 n_cells = {1, 1, 1};
  Vec3 origin;   // lower corner of cell (0, 0, 0) [m]
  Vec3 spacing;  // cell edge lengths [m]

  // A grid of `n_cells` covering the box [origin, origin + size].
  static StaggeredGrid box(Index3 n_cells, Vec3 size, Vec3 origin = {});

  int cells_along(Axis axis) const { return n_cells[index(axis)]; }
  double spacing_along(Axis axis) const { return spacing[index(axis)]; }
  long n_cells_total() const { return long(n_cells[0]) * n_cells[1] * n_cells[2]; }
  // Position of interior cell `cell` in a flat array of the interior cells, x fastest.
  long linear_index(const Index3& cell) const {
    return cell[0] + long(n_cells[0]) * (cell[1] + long(n_cells[1]) * cell[2]);
  }
  double cell_volume() const { return spacing[0] * spacing[1] * spacing[2]; }
  // Area of a face normal to `axis` [m^2].
  double face_area(Axis axis) const { return cell_volume() / spacing_along(axis); }
  // Centre of cell `cell` [m].
  Vec3 cell_centre(const Index3& cell) const;
  // Centre of face `face` of the faces normal to `axis` [m].
  Vec3 face_centre(Axis axis, const Index3& face) const;
  // Edge length of the whole grid along `axis` [m].
  double length_along(Axis axis) const { return cells_along(axis) * spacing_along(axis); }
};

}  // namespace freeboard
