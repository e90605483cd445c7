// Tracer injection: the mass fraction c_b the gas carries in through each boundary face at a time t.
//
// An injection marks a rectangular patch of one side of the domain (the faces whose centres lie in
// [from, to) along the two tangential axes, the rule of the gas inflow segments) with c_b =
// mass_fraction while start_time <= t < stop_time: c = 1 in the orifice gas, 0 in the distributor gas,
// a pulse that tags one bubble, several orifices. Faces no active injection covers carry c_b = 0; where
// patches overlap the later one wins. TracerTransport reads c_b only where the gas flows in, so the
// patch may cover any face of the side. Knows geometry and time only: which sides are inflows is the
// case file's check (casefile/tracer_checks.cpp).
#pragma once

#include <vector>

#include "core/grid_field.hpp"

namespace freeboard::scalar {

struct TracerInjection {
  Axis axis = Axis::y;         // normal of the side
  bool is_high_side = false;   // the side at the upper end of `axis` (false: the lower end)
  Vec3 from;                   // lower corner of the patch [m]; the component along `axis` is ignored
  Vec3 to;                     // upper corner [m]
  double mass_fraction = 1.0;  // c_b [-]
  double start_time = 0.0;     // [s]
  double stop_time = 1e4;      // [s]
  friend bool operator==(const TracerInjection&, const TracerInjection&) = default;
};

// Writes c_b at time `time` [s] into the boundary faces of `inflow_mass_fraction` (every other entry
// is left at zero); `grid` gives the face centres.
void fill_inflow_mass_fraction(const StaggeredGrid& grid, const std::vector<TracerInjection>& injections, double time,
                               FaceVector& inflow_mass_fraction);

}  // namespace freeboard::scalar
