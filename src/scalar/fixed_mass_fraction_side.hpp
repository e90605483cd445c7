// FixedMassFractionSide: a side of the domain whose boundary faces hold a tracer mass fraction c_w for
// the diffusive flux (a Dirichlet condition on diffusion).
//
// By default every non-periodic boundary face passes no diffusive flux (tracer_diffusion.hpp). On a
// fixed side each face adds the two-point flux over the half cell between the face and the interior
// cell P,
//   m_P D A (c_w - c_P) / (dx / 2),
// which enters the tracer budget as injected mass (negative when the tracer diffuses out). The
// advective flux through the face is unchanged: c_b where the gas enters, the upwind interior value where
// it leaves (tracer_advection.hpp), so every coefficient of the forward-Euler step stays non-negative and
// the bound 0 <= c <= 1 still holds for 0 <= c_w <= 1. With zero inflow value at x = 0 (Danckwerts) and
// c_w = 1 at the outlet x = L, the steady 1D solution is c = exp(Pe (x / L - 1)), Pe = u L / D. Knows the
// side and its faces only; the fluxes live in tracer_diffusion.
#pragma once

#include "scalar/tracer_topology.hpp"

namespace freeboard::scalar {

struct FixedMassFractionSide {
  Axis axis = Axis::x;         // normal of the side
  bool is_high_side = false;   // the side at the upper end of `axis` (false: the lower end)
  double mass_fraction = 0.0;  // c_w [-]
  friend bool operator==(const FixedMassFractionSide&, const FixedMassFractionSide&) = default;
};

// True when both name the same side of the domain, whatever their values.
inline bool is_same_side(const FixedMassFractionSide& a, const FixedMassFractionSide& b) {
  return a.axis == b.axis && a.is_high_side == b.is_high_side;
}

// Calls visit(interior_cell) for the interior cell next to every boundary face of `side`. The side must
// lie along a non-periodic axis.
template <class Visit>
void for_each_cell_on_side(const TracerTopology& topology, const FixedMassFractionSide& side, Visit&& visit) {
  const int last = topology.grid.cells_along(side.axis) - 1;
  topology.for_each_face(side.axis, [&](const Index3& face) {
    const int along = face[index(side.axis)];
    if (along != (side.is_high_side ? last + 1 : 0)) return;
    visit(side.is_high_side ? shifted(face, side.axis, -1) : face);
  });
}

}  // namespace freeboard::scalar
