// The vortex detector on the gas solver's lid-driven cavity at Re = 100 (32 x 32 cells, as in
// flow_cavity_test.cpp): the primary vortex is found where Ghia, Ghia & Shin (1982, J. Comput. Phys. 48,
// 387, Table III) put its centre, (x, y) = (0.6172, 0.7344) L, turning clockwise (the lid drags the top
// to +x).
//
// The detector sees the cell-centred interstitial velocity through gas_plane (eps = 1 everywhere), the
// same path as a snapshot, with the default parameters (7 x 7 window, |Gamma2| > 2/pi). Ghia's centre is
// the minimum of the stream function, a point of the lab frame, so the lab-frame Gamma1 centre is the
// one compared; the core-frame centre (the default of the freeboard) is measured too, since the
// primary vortex's core is not symmetric and its mean velocity not zero. The requirement is two cells.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "diagnostics/vortex_frame.hpp"
#include "support/approx.hpp"
#include "support/lid_driven_cavity.hpp"

using namespace freeboard;
using namespace freeboard::diagnostics;

TEST_CASE("the vortex detector finds the primary vortex of the Re = 100 cavity at Ghia's centre",
          "[diagnostics][verification]") {
  const int n = 32;
  const testing::CavitySolution cavity = testing::solve_lid_driven_cavity(n, 100.0);
  const PlaneVector ghia = {0.6172 * testing::cavity_size, 0.7344 * testing::cavity_size};
  const double cell = testing::cavity_size / n;

  for (const CentreFrame frame : {CentreFrame::lab, CentreFrame::core}) {
    VortexParameters parameters;
    parameters.cores.centre_frame = frame;
    VortexTracker tracker;
    VortexPairHistory pairs;
    const VortexFrame found = measure_vortex_frame(0.0, cavity.grid, cavity.state, parameters, tracker, pairs);
    REQUIRE_FALSE(found.cores.empty());
    // The primary vortex fills the middle of the cavity: the largest core.
    const VortexCore& primary =
        *std::max_element(found.cores.begin(), found.cores.end(),
                          [](const VortexCore& a, const VortexCore& b) { return a.n_cells < b.n_cells; });
    const double error = std::hypot(primary.centre[0] - ghia[0], primary.centre[1] - ghia[1]);
    WARN((frame == CentreFrame::lab ? "lab" : "core")
         << "-frame centre (" << primary.centre[0] << ", " << primary.centre[1] << "), " << error / cell
         << " cells from Ghia's; " << found.cores.size() << " cores, the primary " << primary.n_cells
         << " cells, circulation " << primary.circulation << " m^2/s, peak |Gamma1| " << primary.peak_gamma1
         << ", convection (" << primary.velocity[0] << ", " << primary.velocity[1] << ") m/s");
    CHECK(primary.sense == -1);
    CHECK(primary.circulation < 0.0);
    // Within a cell; the lab-frame centre is measured within half a cell (docs/vortex-detection.md).
    CHECK(error < 2.0 * cell);
    if (frame == CentreFrame::lab) CHECK(error < 0.5 * cell);
  }
}
