#include "scalar/tracer_advection.hpp"

namespace freeboard::scalar {

void fill_mass_fraction_ghosts(const TracerTopology& topology, const FaceVector& mass_flux,
                               const FaceVector& inflow_mass_fraction, CellField& mass_fraction) {
  for (Axis axis : all_axes) {
    if (topology.is_periodic(axis)) continue;
    const int n = topology.grid.cells_along(axis);
    topology.for_each_face(axis, [&](const Index3& face) {
      const int along = face[index(axis)];
      if (along != 0 && along != n) return;
      const bool low_side = along == 0;
      const Index3 ghost = low_side ? shifted(face, axis, -1) : face;
      const Index3 interior = low_side ? face : shifted(face, axis, -1);
      const double flux = mass_flux[axis](face);
      const bool enters = low_side ? flux > 0.0 : flux < 0.0;
      mass_fraction(ghost) = enters ? inflow_mass_fraction[axis](face) : mass_fraction(interior);
    });
  }
}

BoundaryFlow add_advection_rate(const TracerTopology& topology, TvdLimiter limiter, const FaceVector& mass_flux,
                                const CellField& mass_fraction, CellField& rate) {
  const double inverse_volume = 1.0 / topology.grid.cell_volume();
  BoundaryFlow boundary;
  for (Axis axis : all_axes) {
    topology.for_each_face(axis, [&](const Index3& face) {
      const double flux = mass_flux[axis](face);
      const Index3 below = topology.wrapped(shifted(face, axis, -1));
      const Index3 above = topology.wrapped(face);
      const bool positive = flux >= 0.0;
      const Index3& upwind = positive ? below : above;
      double face_value = mass_fraction(upwind);
      if (topology.is_boundary_face(axis, face)) {
        // Plain upwind: the inflow value (held in the ghost) or the outgoing interior value.
        const double tracer_flow = flux * face_value;
        const bool low_side = face[index(axis)] == 0;
        if (low_side == positive) boundary.inflow += std::fabs(tracer_flow);
        else boundary.outflow += std::fabs(tracer_flow);
        if (low_side) rate(above) += tracer_flow * inverse_volume;
        else rate(below) -= tracer_flow * inverse_volume;
        return;
      }
      const Index3& downwind = positive ? above : below;
      const Index3 upwind_far = topology.wrapped(shifted(upwind, axis, positive ? -1 : 1));
      face_value += tvd_face_correction(limiter, mass_fraction(upwind_far), face_value, mass_fraction(downwind));
      const double tracer_flow = flux * face_value * inverse_volume;
      rate(below) -= tracer_flow;
      rate(above) += tracer_flow;
    });
  }
  return boundary;
}

}  // namespace freeboard::scalar
