#include "flow/boundary_conditions.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace freeboard::flow {

bool InflowSegment::covers(const Vec3& point, int normal_axis) const {
  for (int d = 0; d < 3; ++d) {
    if (d == normal_axis) continue;
    if (point[d] < from[d] || point[d] >= to[d]) return false;
  }
  return true;
}

double BoundaryCondition::inflow_velocity(const Vec3& point, int normal_axis, double time) const {
  // Segments in order: each one that covers the point replaces what the earlier ones give, from its
  // start time on, blending in linearly over its ramp.
  double velocity = 0.0;
  for (const InflowSegment& segment : segments) {
    if (!segment.covers(point, normal_axis) || time < segment.start_time) continue;
    const double fraction =
        segment.ramp_time > 0.0 ? std::min(1.0, (time - segment.start_time) / segment.ramp_time) : 1.0;
    velocity += fraction * (segment.superficial_velocity - velocity);
  }
  return velocity;
}

bool BoundarySet::has_outlet() const {
  for (const auto& pair : sides)
    for (const auto& side : pair)
      if (side.kind == BoundaryKind::outlet) return true;
  return false;
}

void check_boundaries(const BoundarySet& boundaries) {
  for (Axis axis : all_axes) {
    const bool low = boundaries.at(axis, Side::low).kind == BoundaryKind::periodic;
    const bool high = boundaries.at(axis, Side::high).kind == BoundaryKind::periodic;
    FREEBOARD_CHECK(low == high, CaseError,
                    "boundary: the " << name(axis) << "-low side is " << (low ? "" : "not ") << "periodic but the "
                                     << name(axis) << "-high side is " << (high ? "" : "not ")
                                     << "periodic; periodic sides come in pairs");
  }
}

}  // namespace freeboard::flow
