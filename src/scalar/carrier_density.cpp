#include "scalar/carrier_density.hpp"

namespace freeboard::scalar {

CellField carrier_density_rate(const TracerTopology& topology, const FaceVector& mass_flux) {
  const StaggeredGrid& grid = topology.grid;
  const double inverse_volume = 1.0 / grid.cell_volume();
  CellField rate(grid, 0.0);
  for (Axis axis : all_axes) {
    topology.for_each_face(axis, [&](const Index3& face) {
      const double flux = mass_flux[axis](face) * inverse_volume;
      const Index3 below = topology.wrapped(shifted(face, axis, -1));
      const Index3 above = topology.wrapped(face);
      // A boundary face feeds only its interior cell; the ghost's entry is never read.
      rate(below) -= flux;
      rate(above) += flux;
    });
  }
  return rate;
}

void carrier_density_at(const CellField& start, const CellField& rate, double tau, CellField& density) {
  for_each_interior(start.layout, [&](const Index3& cell) { density(cell) = start(cell) + tau * rate(cell); });
}

}  // namespace freeboard::scalar
