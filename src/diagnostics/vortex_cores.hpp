// Vortex cores in the criteria of one plane: where they are, which way they turn, how strong they are.
//
// A core is a face-connected region of gas cells where |Gamma2| > 2/pi with one sign of Gamma2
// (Graftieaux et al. 2001: rotation dominates strain there; in the small-window limit Omega/|mu| > 1),
// of at least `min_core_cells` cells, and passes two checks of ASDA (docs/model.md §22): the
// peak |Gamma1| of the core is at least `min_peak_gamma1`, and at least `min_swirling_fraction` of its
// cells have lambda_ci > 0. Per core (docs/model.md §22):
//   - the convection velocity u_c: the mean velocity of the core's cells [m/s];
//   - the centre: the cell of largest |Gamma1| refined along x and along y by the vertex of the parabola
//     through it and its two neighbours (kept within half a cell; no shift along an axis where a
//     neighbour is not gas or the three values are no maximum). Gamma1 is taken in the core's frame,
//     u - u_c, by default: a drifting vortex's lab-frame Gamma1 peaks where the drift cancels the swirl,
//     off the centre by about drift / (omega/2) (docs/vortex-detection.md); `centre_frame = lab` uses
//     u itself (right for a steady vortex, as in the cavity);
//   - the rotation sense: the sign of Gamma2 in the core, +1 counter-clockwise;
//   - the circulation Gamma = sum over the core's cells of omega dx dy [m^2/s], by Stokes the circulation
//     around the core's edge; the area, the equivalent radius r_e = sqrt(A / pi), the peak |Gamma1| and
//     lambda_ci and the fraction of cells with lambda_ci > 0.
// Cores come in the order of their first cell, x fastest. Deliberately not here: time (vortex_tracker.hpp).
#pragma once

#include <numbers>
#include <vector>

#include "diagnostics/vortex_criteria.hpp"

namespace freeboard::diagnostics {

enum class CentreFrame { core, lab };

struct CoreParameters {
  double gamma2_threshold = 2.0 / std::numbers::pi;  // Graftieaux's core boundary [-]
  // Fewest cells of a core: 9, a 3 x 3 block, the least that the central differences of lambda_ci and
  // the three-point centre fit resolve. ASDA's r_e >= 4 cells (about 50 cells) suits PIV fields hundreds
  // of vectors wide; the paper's bed is 61 cells wide.
  int min_core_cells = 9;
  double min_peak_gamma1 = 0.89;       // ASDA's gamma_min (docs/model.md §22) [-]
  double min_swirling_fraction = 0.5;  // docs/model.md §22 [-]
  CentreFrame centre_frame = CentreFrame::core;
};

struct VortexCore {
  int sense = 0;  // +1 counter-clockwise, -1 clockwise (seen from +z)
  int n_cells = 0;
  double area = 0.0;                    // [m^2]
  double equivalent_radius = 0.0;       // sqrt(area / pi) [m]
  PlaneVector centre = {0.0, 0.0};      // [m]
  PlaneVector velocity = {0.0, 0.0};    // u_c [m/s]
  double circulation = 0.0;             // [m^2/s], > 0 counter-clockwise
  double peak_gamma1 = 0.0;             // |Gamma1| at the centre cell, in the centre frame [-]
  double peak_swirling_strength = 0.0;  // [1/s]
  double swirling_fraction = 0.0;       // of the cells with lambda_ci > 0 [-]
};

// The cores of `plane` with its `criteria` (computed with `criteria_parameters`).
std::vector<VortexCore> find_vortex_cores(const VortexPlane& plane, const VortexCriteria& criteria,
                                          const CriteriaParameters& criteria_parameters,
                                          const CoreParameters& parameters);

}  // namespace freeboard::diagnostics
