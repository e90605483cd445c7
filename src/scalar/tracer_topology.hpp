// TracerTopology: which cells and faces the tracer stencils visit on a grid with periodic axes.
//
// Along a periodic axis a cell index wraps modulo n, and face n is face 0 (only faces 0..n-1 are
// distinct; the library reads the mass flux on face 0). Along a non-periodic axis faces 0 and n are
// boundary faces and the cells -1 and n are the ghost layer of core/grid_field.hpp. The stencils reach
// at most two cells upwind of a face, which for a non-periodic axis never leaves the ghost layer because
// boundary faces take the plain upwind value. Knows index arithmetic only, not what is stored.
#pragma once

#include <array>

#include "core/grid_field.hpp"

namespace freeboard::scalar {

struct TracerTopology {
  StaggeredGrid grid;
  std::array<bool, 3> periodic = {false, false, false};

  bool is_periodic(Axis axis) const { return periodic[index(axis)]; }

  // `cell` with the coordinates along periodic axes wrapped into 0..n-1; others unchanged.
  Index3 wrapped(Index3 cell) const {
    for (Axis axis : all_axes) {
      const int a = index(axis);
      const int n = grid.n_cells[a];
      if (periodic[a]) cell[a] = ((cell[a] % n) + n) % n;
    }
    return cell;
  }

  // True when a face normal to `axis` at `face` lies on a non-periodic side of the domain.
  bool is_boundary_face(Axis axis, const Index3& face) const {
    const int a = index(axis);
    return !periodic[a] && (face[a] == 0 || face[a] == grid.n_cells[a]);
  }

  // Position of an interior cell in a flat array, x fastest (the order of for_each_interior).
  long linear_index(const Index3& cell) const { return grid.linear_index(cell); }

  // Calls visit(face) for every distinct face normal to `axis`, boundary faces included.
  template <class Visit>
  void for_each_face(Axis axis, Visit&& visit) const {
    Index3 end = grid.n_cells;
    if (!is_periodic(axis)) end[index(axis)] += 1;
    for (int k = 0; k < end[2]; ++k)
      for (int j = 0; j < end[1]; ++j)
        for (int i = 0; i < end[0]; ++i) visit(Index3{i, j, k});
  }
};

}  // namespace freeboard::scalar
