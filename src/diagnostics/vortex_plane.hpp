// VortexPlane: the gas velocity in the vertical x-y plane at cell centres, with the cells that hold
// particles masked out: the field the vortex criteria read (vortex_criteria.hpp).
//
// The velocity of plane cell (i, j) is the interstitial gas velocity at the cell centre, u_c = (u_low +
// u_high) / 2 per axis (flow/cell_centred_velocity.hpp), averaged over the nz cells through the slab
// thickness (one cell in pseudo 2D); only its x and y components are kept. A plane cell counts as gas
// (`is_gas`) only when eps > void_threshold in every cell of its column through the thickness: the
// bed, dense splashes and single ejected particles are left out of every Graftieaux sum and every
// velocity gradient, as PIV outliers are (docs/model.md §22: mask (1 - eps) > 0.05). The
// default threshold 0.95 is that rule (VortexParameters, vortex_frame.hpp). With a surface threshold,
// a cell also counts only above the bed surface y_s of its column (bubbles.hpp, the same rule as the
// bubbles'): the vortices sought are the freeboard's, and the eps mask alone admits the gas of bubbles
// and of the jet channel inside the bed, whose swirl is not a freeboard vortex. Deliberately not here:
// filtering to a PIV-like interrogation window; the cells are used as they are.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "flow/flow_state.hpp"

namespace freeboard::diagnostics {

using PlaneVector = std::array<double, 2>;  // (x, y) components

struct VortexPlane {
  int n_x = 0, n_y = 0;
  PlaneVector origin = {0.0, 0.0};    // lower-left corner of cell (0, 0) [m]
  PlaneVector spacing = {0.0, 0.0};   // cell edge lengths [m]
  std::vector<PlaneVector> velocity;  // [m/s], cell (i, j) at i + n_x j
  std::vector<char> is_gas;           // 1 where the cell takes part

  VortexPlane() = default;
  // An n_x x n_y plane at rest, every cell gas.
  VortexPlane(int cells_x, int cells_y, PlaneVector lower_corner, PlaneVector cell_size)
      : n_x(cells_x),
        n_y(cells_y),
        origin(lower_corner),
        spacing(cell_size),
        velocity(std::size_t(cells_x) * std::size_t(cells_y), PlaneVector{0.0, 0.0}),
        is_gas(std::size_t(cells_x) * std::size_t(cells_y), 1) {}

  std::size_t at(int i, int j) const { return std::size_t(i) + std::size_t(n_x) * std::size_t(j); }
  bool contains(int i, int j) const { return i >= 0 && i < n_x && j >= 0 && j < n_y; }
  bool is_gas_cell(int i, int j) const { return contains(i, j) && is_gas[at(i, j)] != 0; }
  // Centre of cell (i, j) [m].
  PlaneVector centre(int i, int j) const {
    return {origin[0] + (i + 0.5) * spacing[0], origin[1] + (j + 0.5) * spacing[1]};
  }
};

// The plane of `state` on `grid`: thickness-averaged interstitial velocity, gas where every cell of the
// column has eps > void_threshold [-] and, when `surface_threshold` [-] is given, where the cell centre
// lies above the column's bed surface at that threshold.
VortexPlane gas_plane(const StaggeredGrid& grid, const flow::FlowState& state, double void_threshold,
                      std::optional<double> surface_threshold = std::nullopt);

}  // namespace freeboard::diagnostics
