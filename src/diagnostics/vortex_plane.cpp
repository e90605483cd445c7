// VortexPlane: see vortex_plane.hpp.
#include "diagnostics/vortex_plane.hpp"

#include "diagnostics/bubbles.hpp"
#include "flow/cell_centred_velocity.hpp"

namespace freeboard::diagnostics {

VortexPlane gas_plane(const StaggeredGrid& grid, const flow::FlowState& state, double void_threshold,
                      std::optional<double> surface_threshold) {
  VortexPlane plane(grid.n_cells[0], grid.n_cells[1], {grid.origin[0], grid.origin[1]},
                    {grid.spacing[0], grid.spacing[1]});
  const int n_z = grid.n_cells[2];
  for_each_interior(state.void_fraction.layout, [&](const Index3& cell) {
    const std::size_t k = plane.at(cell[0], cell[1]);
    const Vec3 velocity = flow::interstitial_velocity_at(state, cell);
    for (int a = 0; a < 2; ++a) plane.velocity[k][std::size_t(a)] += velocity[a] / n_z;
    // `!(eps > threshold)` also masks a NaN void fraction.
    if (!(state.void_fraction(cell) > void_threshold)) plane.is_gas[k] = 0;
  });
  if (surface_threshold) {
    const std::vector<double> surface = bed_surface_heights(grid, state.void_fraction, *surface_threshold);
    for (int j = 0; j < plane.n_y; ++j)
      for (int i = 0; i < plane.n_x; ++i)
        if (!(plane.centre(i, j)[1] > surface[std::size_t(i)])) plane.is_gas[plane.at(i, j)] = 0;
  }
  return plane;
}

}  // namespace freeboard::diagnostics
