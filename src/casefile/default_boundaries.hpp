// The default gas boundaries: the reference bed's distributor, orifice, outlet and walls.
//
// A side that no [[boundary]] entry names keeps its condition from this set. It is defined once here
// and follows the domain size, so that a narrower or shallower box still gets a closed, consistent set:
//   y-low   inflow: the whole distributor, [0, size_x] x [0, size_z], at 0.665 m/s superficial (U_mf of
//           the reference particles by the Beetstra drag, docs/model.md §23), and over it the orifice, the
//           central 9.84 mm along x (clipped to the width), at 3.64 m/s, the later segment winning;
//   y-high  outlet at 101325 Pa;
//   x-low, x-high  no-slip walls at rest (the side walls of the bed);
//   z-low, z-high  free-slip walls (the front and back plates of the pseudo-2D slab, whose boundary
//           layers the single cell through the thickness cannot resolve).
// For the reference domain [0.2001, 0.5328, 0.0096] the orifice spans x in [0.09513, 0.10497] m.
#pragma once

#include "core/vec3.hpp"
#include "flow/boundary_conditions.hpp"

namespace freeboard::casefile {

// The default set for the box [0, domain_size] [m].
flow::BoundarySet default_boundaries(const Vec3& domain_size);

}  // namespace freeboard::casefile
