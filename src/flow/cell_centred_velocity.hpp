// The gas velocity at a cell centre, from the staggered faces: what plots, averages and diagnostics use.
//
// Interstitial u_c = (u_low + u_high) / 2 along each axis (the two faces normal to it), and superficial
// U_c = ((eps_f u)_low + (eps_f u)_high) / 2 with eps_f = (eps_L + eps_R) / 2 on each face, the
// superficial velocity U = eps u of the reference paper's Figs. 3-5. Ghost values of eps (filled by the
// solver) close the boundary faces. Second-order at cell centres on a uniform grid.
#pragma once

#include "core/vec3.hpp"
#include "flow/flow_state.hpp"

namespace freeboard::flow {

inline Vec3 interstitial_velocity_at(const FlowState& state, const Index3& cell) {
  Vec3 velocity;
  for (const Axis axis : all_axes)
    velocity[index(axis)] = 0.5 * (state.velocity[axis](cell) + state.velocity[axis](shifted(cell, axis, 1)));
  return velocity;
}

inline Vec3 superficial_velocity_at(const FlowState& state, const Index3& cell) {
  Vec3 velocity;
  for (const Axis axis : all_axes) {
    const Index3 above = shifted(cell, axis, 1);
    const double low = 0.5 * (state.void_fraction(shifted(cell, axis, -1)) + state.void_fraction(cell));
    const double high = 0.5 * (state.void_fraction(cell) + state.void_fraction(above));
    velocity[index(axis)] = 0.5 * (low * state.velocity[axis](cell) + high * state.velocity[axis](above));
  }
  return velocity;
}

}  // namespace freeboard::flow
