// Builders for the vortex-detection tests: Lamb-Oseen vortices sampled on a VortexPlane.
//
// Lamb-Oseen: v_theta(r) = Gamma / (2 pi r) (1 - exp(-r^2 / r_c^2)), vorticity
// omega(r) = Gamma / (pi r_c^2) exp(-r^2 / r_c^2), circulation inside radius R Gamma (1 - exp(-R^2/r_c^2)),
// counter-clockwise for Gamma > 0.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "diagnostics/vortex_plane.hpp"

namespace freeboard::testing {

struct LambOseen {
  diagnostics::PlaneVector centre;  // [m]
  double circulation = 0.0;         // Gamma [m^2/s]
  double core_radius = 0.0;         // r_c [m]

  // The velocity it induces at `point` [m/s].
  diagnostics::PlaneVector velocity_at(const diagnostics::PlaneVector& point) const {
    const double dx = point[0] - centre[0], dy = point[1] - centre[1];
    const double r2 = dx * dx + dy * dy;
    if (r2 == 0.0) return {0.0, 0.0};
    // v_theta / r, finite as r -> 0.
    const double angular =
        circulation / (2.0 * std::numbers::pi * r2) * (1.0 - std::exp(-r2 / (core_radius * core_radius)));
    return {-angular * dy, angular * dx};
  }
  // The circulation inside a circle of radius `radius` about the centre [m^2/s].
  double circulation_within(double radius) const {
    return circulation * (1.0 - std::exp(-radius * radius / (core_radius * core_radius)));
  }
};

// An n_x x n_y plane of `cell` [m] square cells from the origin with the vortices and a uniform drift [m/s].
inline diagnostics::VortexPlane lamb_oseen_plane(int n_x, int n_y, double cell, const std::vector<LambOseen>& vortices,
                                                 diagnostics::PlaneVector drift = {0.0, 0.0}) {
  diagnostics::VortexPlane plane(n_x, n_y, {0.0, 0.0}, {cell, cell});
  for (int j = 0; j < n_y; ++j)
    for (int i = 0; i < n_x; ++i) {
      diagnostics::PlaneVector& velocity = plane.velocity[plane.at(i, j)];
      velocity = drift;
      for (const LambOseen& vortex : vortices) {
        const diagnostics::PlaneVector induced = vortex.velocity_at(plane.centre(i, j));
        velocity[0] += induced[0];
        velocity[1] += induced[1];
      }
    }
  return plane;
}

}  // namespace freeboard::testing
