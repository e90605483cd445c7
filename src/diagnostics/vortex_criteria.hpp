// Vortex criteria on a VortexPlane: Graftieaux's Gamma1 and Gamma2, the swirling strength lambda_ci and
// the vorticity, one value per plane cell.
//
// Graftieaux, Michard & Grosjean (2001), Meas. Sci. Technol. 12, 1422, eqs. (7)-(8): over the cells M of
// a square window S of (2r+1)^2 cells around P (r = gamma_radius), P itself left out,
//   Gamma1(P) = (1/N) sum_M [(PM x u_M) . e_z] / (|PM| |u_M|),
//   Gamma2(P) = (1/N) sum_M [(PM x (u_M - u~_P)) . e_z] / (|PM| |u_M - u~_P|),
// where u~_P is the mean velocity of the window (P included) and N the number of gas cells M. |Gamma1|
// peaks at a vortex centre, with the sign of the rotation (+ counter-clockwise, e_z out of the x-y
// plane); Gamma2 is Galilean invariant and |Gamma2| > 2/pi marks where rotation dominates strain (the
// core, vortex_cores.hpp). A term whose velocity is zero adds nothing but still counts in N. Only gas
// cells take part (vortex_plane.hpp): P must be gas, and so must every M that is summed; when fewer than
// `min_window_fraction` of the window's cells are gas (the window crosses the bed, a wall corner), both
// Gammas are 0 at P, so P cannot belong to a core.
//
// Swirling strength (Zhou, Adrian, Balachandar & Kendall 1999, J. Fluid Mech. 387, 353): the imaginary
// part of the complex eigenvalue pair of the 2D velocity gradient G = grad u,
//   lambda_ci = sqrt(det G - (tr G)^2 / 4) where positive, else 0   [1/s],
// and the vorticity omega = dv/dx - du/dy [1/s]. The derivatives are central differences between gas
// neighbours, one-sided where one neighbour is masked or outside the plane, and undefined (lambda_ci =
// omega = 0) where both are. Deliberately not here: finding cores in these fields (vortex_cores.hpp).
#pragma once

#include <vector>

#include "diagnostics/vortex_plane.hpp"

namespace freeboard::diagnostics {

struct CriteriaParameters {
  // Half-width r of the Graftieaux window in cells: 3 gives ASDA's 7 x 7 default (docs/model.md §22;
  // at least 2, at most about the core radius).
  int gamma_radius = 3;
  // Fewest gas cells, as a fraction of the (2r+1)^2 - 1 window cells, for Gamma at a cell: 0.5 keeps a
  // window that a wall halves (27 of 48 cells at r = 3) and drops one in a corner (15 of 48).
  double min_window_fraction = 0.5;
};

struct VortexCriteria {
  std::vector<double> gamma1;             // [-], per plane cell (VortexPlane::at)
  std::vector<double> gamma2;             // [-]
  std::vector<double> swirling_strength;  // lambda_ci [1/s]
  std::vector<double> vorticity;          // omega [1/s]
};

VortexCriteria vortex_criteria(const VortexPlane& plane, const CriteriaParameters& parameters);

// Gamma1 at cell (i, j) of the velocity seen from a frame moving with `frame_velocity` [m/s] (zero: the
// lab frame); 0 under the rules above. The core centre (vortex_cores.hpp) uses it in the core's frame.
double gamma1_at(const VortexPlane& plane, int i, int j, const CriteriaParameters& parameters,
                 const PlaneVector& frame_velocity);

}  // namespace freeboard::diagnostics
