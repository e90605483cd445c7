// The upward tracer flux through the sampling line: see sampling_line_flux.hpp.
#include "diagnostics/sampling_line_flux.hpp"

#include <algorithm>
#include <cmath>

#include "flow/cell_centred_velocity.hpp"

namespace freeboard::diagnostics {

std::vector<double> upward_tracer_flux(const StaggeredGrid& grid, const flow::FlowState& gas, const CellField& tracer,
                                       const std::vector<double>& surface_heights,
                                       const std::vector<double>& surface_velocities, int sampling_height) {
  const int ny = grid.n_cells[1], nz = grid.n_cells[2];
  std::vector<double> fluxes(std::size_t(grid.n_cells[0]), 0.0);
  for (int i = 0; i < grid.n_cells[0]; ++i) {
    const double line_height = surface_heights[std::size_t(i)] + sampling_height * grid.spacing[1];
    // Row below the line and the weight of the row above; cell centres sit at (j + 1/2) dy.
    const double position = (line_height - grid.origin[1]) / grid.spacing[1] - 0.5;
    int below = int(std::floor(position));
    double weight = position - below;
    if (below < 0 || below >= ny - 1) {
      below = std::clamp(below, 0, ny - 1);
      weight = 0.0;
    }
    const int above = std::min(below + 1, ny - 1);
    double flux = 0.0;
    for (int k = 0; k < nz; ++k) {
      auto tracer_density = [&](int j) {  // eps c rho [kg/m^3]
        const Index3 cell = {i, j, k};
        return gas.void_fraction(cell) * tracer(cell) * gas.density(cell);
      };
      auto vertical_velocity = [&](int j) { return flow::interstitial_velocity_at(gas, {i, j, k})[1]; };
      const double carried = (1.0 - weight) * tracer_density(below) * vertical_velocity(below) +
                             weight * tracer_density(above) * vertical_velocity(above);
      const double density = (1.0 - weight) * tracer_density(below) + weight * tracer_density(above);
      flux += std::max(0.0, carried - surface_velocities[std::size_t(i)] * density) / nz;
    }
    fluxes[std::size_t(i)] = flux;
  }
  return fluxes;
}

}  // namespace freeboard::diagnostics
