// Vortex detection on one plane: lambda_ci and omega exact on linear fields; a Lamb-Oseen vortex found
// with its centre, sense and circulation, with and without a uniform drift (Gamma2 is Galilean
// invariant, the lab-frame Gamma1 peak moves to where the drift cancels the swirl); masked cells never
// take part.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "diagnostics/vortex_frame.hpp"
#include "support/approx.hpp"
#include "support/vortex_builders.hpp"

using namespace freeboard;
using namespace freeboard::diagnostics;
using freeboard::testing::approx;
using freeboard::testing::LambOseen;

namespace {

constexpr double cell = 1e-3;  // [m]
constexpr int n = 64;
// Off the cell centres, so that the sub-cell fit has work to do; r_c = 4 cells, Gamma = 0.01 m^2/s
// (v_max = 0.25 m/s at r_max = 1.12 r_c).
const LambOseen vortex{{0.0323, 0.0307}, 0.01, 0.004};

std::vector<VortexCore> cores_of(const VortexPlane& plane, const VortexParameters& parameters = {}) {
  return find_vortex_cores(plane, vortex_criteria(plane, parameters.criteria), parameters.criteria, parameters.cores);
}

double distance(const PlaneVector& a, const PlaneVector& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

}  // namespace

TEST_CASE("vortex criteria: lambda_ci and omega of linear fields are exact", "[unit][diagnostics]") {
  // Central differences of a linear field are exact: round-off only, 1e-12 of the rates of 1 to 10 1/s.
  VortexPlane rotation(8, 8, {0.0, 0.0}, {cell, cell}), strain = rotation, shear = rotation;
  const double angular_velocity = 3.0, strain_rate = 5.0, shear_rate = 7.0;  // [1/s]
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) {
      const PlaneVector x = rotation.centre(i, j);
      rotation.velocity[rotation.at(i, j)] = {-angular_velocity * x[1], angular_velocity * x[0]};
      strain.velocity[strain.at(i, j)] = {strain_rate * x[0], -strain_rate * x[1]};
      shear.velocity[shear.at(i, j)] = {shear_rate * x[1], 0.0};
    }
  const CriteriaParameters parameters{.gamma_radius = 2};
  const VortexCriteria turning = vortex_criteria(rotation, parameters);
  const VortexCriteria straining = vortex_criteria(strain, parameters);
  const VortexCriteria shearing = vortex_criteria(shear, parameters);
  for (std::size_t k = 0; k < turning.vorticity.size(); ++k) {
    // Solid-body rotation: eigenvalues +-i Omega, omega = 2 Omega; strain: real eigenvalues; shear: a
    // double zero eigenvalue (det = 0), the vorticity of the shear only.
    CHECK(turning.swirling_strength[k] == approx(angular_velocity, 1e-12 * angular_velocity, 0.0));
    CHECK(turning.vorticity[k] == approx(2.0 * angular_velocity, 1e-12 * angular_velocity, 0.0));
    CHECK(straining.swirling_strength[k] == 0.0);
    CHECK(straining.vorticity[k] == approx(0.0, 1e-12 * strain_rate, 0.0));
    CHECK(shearing.swirling_strength[k] == 0.0);
    CHECK(shearing.vorticity[k] == approx(-shear_rate, 1e-12 * shear_rate, 0.0));
  }
}

TEST_CASE("a Lamb-Oseen vortex is one core with its centre, sense and circulation", "[unit][diagnostics]") {
  for (const double sign : {1.0, -1.0}) {
    LambOseen turning = vortex;
    turning.circulation *= sign;
    const std::vector<VortexCore> cores = cores_of(testing::lamb_oseen_plane(n, n, cell, {turning}));
    REQUIRE(cores.size() == 1);
    const VortexCore& core = cores[0];
    const double centre_error = distance(core.centre, turning.centre);
    const double expected = turning.circulation_within(core.equivalent_radius);
    WARN("Lamb-Oseen, Gamma = " << turning.circulation << ": " << core.n_cells << " cells, r_e = "
                                << core.equivalent_radius / turning.core_radius << " r_c, centre error "
                                << centre_error / cell << " cells, circulation " << core.circulation << " against "
                                << expected << " inside r_e, peak |Gamma1| " << core.peak_gamma1);
    CHECK(core.sense == int(sign));
    // The parabola through the |Gamma1| peak of a smooth, symmetric vortex finds the centre to a small
    // fraction of a cell (measured 0.02); a tenth of a cell still fails a fit that is off by one step.
    CHECK(centre_error < 0.1 * cell);
    // The circulation of the core's cells against that of a circle of the same area: the staircase
    // edge and the second-order omega differ by about 1 % (measured), so the bound is 5 %.
    CHECK(core.circulation == approx(expected, 0.0, 0.05));
    // An axisymmetric vortex has every window velocity perpendicular to its arm at the centre: |Gamma1|
    // near 1; the threshold 0.89 would pass 0.9, so require 0.99.
    CHECK(core.peak_gamma1 > 0.99);
    // lambda_ci > 0 only inside r_max = 1.12 r_c, where v_theta still grows; the Gamma2 core reaches a
    // little further (r_e = 1.19 r_c measured): the fraction is about (r_max / r_e)^2 = 0.89 (measured
    // 0.92); 0.05 is the staircase of a 71-cell disc.
    CHECK(core.swirling_fraction ==
          approx(std::pow(1.121 * turning.core_radius / core.equivalent_radius, 2), 0.05, 0.0));
    // The convection velocity of a core at rest is zero up to its staircase, a 71-cell disc about an
    // off-grid centre whose rim cells (at v_max = 0.25 m/s) do not balance: 3 % of v_max measured, < 5 %.
    CHECK(std::hypot(core.velocity[0], core.velocity[1]) < 0.05 * 0.25);
  }
}

TEST_CASE("a drifting Lamb-Oseen vortex keeps its Gamma2 core; its lab-frame Gamma1 peak moves off centre",
          "[unit][diagnostics]") {
  const double drift = 0.1;  // upward [m/s], 0.4 v_max
  const VortexPlane still = testing::lamb_oseen_plane(n, n, cell, {vortex});
  const VortexPlane drifting = testing::lamb_oseen_plane(n, n, cell, {vortex}, {0.0, drift});
  const VortexCriteria at_rest = vortex_criteria(still, {});
  const VortexCriteria moving = vortex_criteria(drifting, {});
  double largest_change = 0.0;
  for (std::size_t k = 0; k < at_rest.gamma2.size(); ++k)
    largest_change = std::max(largest_change, std::fabs(moving.gamma2[k] - at_rest.gamma2[k]));
  // Galilean invariance: the window mean takes the drift out exactly, up to round-off of the sums,
  // amplified in the far field where u - u~ is small against the drift (6e-13 measured).
  CHECK(largest_change < 1e-10);

  const std::vector<VortexCore> reference = cores_of(still);
  VortexParameters lab;
  lab.cores.centre_frame = CentreFrame::lab;
  lab.cores.min_peak_gamma1 = 0.0;  // the lab-frame peak is lower with a drift; measured here, not gated
  const std::vector<VortexCore> in_core_frame = cores_of(drifting), in_lab_frame = cores_of(drifting, lab);
  REQUIRE(reference.size() == 1);
  REQUIRE(in_core_frame.size() == 1);
  REQUIRE(in_lab_frame.size() == 1);
  CHECK(in_core_frame[0].n_cells == reference[0].n_cells);
  // A uniform drift carries no vorticity: the same circulation to round-off.
  CHECK(in_core_frame[0].circulation == approx(reference[0].circulation, 0.0, 1e-9));
  // The core's mean velocity is the drift plus the staircase imbalance of the core at rest (< 5 % of
  // v_max, as there).
  CHECK(in_core_frame[0].velocity[1] == approx(drift, 0.05 * 0.25, 0.0));
  const double core_frame_error = distance(in_core_frame[0].centre, vortex.centre);
  // The lab-frame flow stagnates left of the centre where the counter-clockwise swirl, downward there,
  // cancels the drift: v_theta(r_s) = drift, solved by bisection inside r_max.
  double low = 0.0, high = 1.12 * vortex.core_radius;
  for (int step = 0; step < 60; ++step) {
    const double middle = 0.5 * (low + high);
    (vortex.velocity_at({vortex.centre[0] + middle, vortex.centre[1]})[1] < drift ? low : high) = middle;
  }
  const PlaneVector stagnation = {vortex.centre[0] - low, vortex.centre[1]};
  const double lab_offset = distance(in_lab_frame[0].centre, vortex.centre);
  WARN("drift " << drift << " m/s: largest change of Gamma2 " << largest_change << "; core-frame centre error "
                << core_frame_error / cell << " cells; lab-frame centre " << lab_offset / cell << " cells off centre, "
                << distance(in_lab_frame[0].centre, stagnation) / cell << " cells from the stagnation point "
                << low / cell << " cells left of it; lab-frame peak |Gamma1| " << in_lab_frame[0].peak_gamma1);
  // In the core's frame the drift is gone: the centre as at rest (a tenth of a cell, as there).
  CHECK(core_frame_error < 0.1 * cell);
  // The lab-frame peak sits near the stagnation point (1.04 cells left of the centre): within half a
  // cell of it (measured 0.16; the 7 x 7 window averages the angles over 3 cells around it), and at
  // least a cell off the centre (measured 1.20), which a drift-blind fit would not be.
  CHECK(distance(in_lab_frame[0].centre, stagnation) < 0.5 * cell);
  CHECK(lab_offset > 1.0 * cell);
}

TEST_CASE("masked cells never take part in the criteria or the cores", "[unit][diagnostics]") {
  VortexPlane plane = testing::lamb_oseen_plane(n, n, cell, {vortex});
  const VortexCriteria clean = vortex_criteria(plane, {});
  // A splash of particles over the right edge of the core (which reaches to cell 36): cells 35..38 x
  // 28..33, masked, with a NaN velocity that would spoil any sum it entered.
  const int splash_low_i = 35, splash_high_i = 38, splash_low_j = 28, splash_high_j = 33;
  for (int j = splash_low_j; j <= splash_high_j; ++j)
    for (int i = splash_low_i; i <= splash_high_i; ++i) {
      plane.is_gas[plane.at(i, j)] = 0;
      plane.velocity[plane.at(i, j)] = {std::numeric_limits<double>::quiet_NaN(), 1e6};
    }
  const VortexCriteria masked = vortex_criteria(plane, {});
  const int r = CriteriaParameters{}.gamma_radius;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t k = plane.at(i, j);
      INFO("cell " << i << ", " << j);
      // No NaN and no 1e6 leaks anywhere: every value is a sine average or a finite difference of gas.
      CHECK(std::isfinite(masked.gamma1[k]));
      CHECK(std::isfinite(masked.gamma2[k]));
      CHECK(std::isfinite(masked.vorticity[k]));
      CHECK(std::fabs(masked.vorticity[k]) < 1e3);
      if (!plane.is_gas[k]) {
        CHECK(masked.gamma2[k] == 0.0);
        CHECK(masked.swirling_strength[k] == 0.0);
      }
      // Cells whose window misses the splash are computed exactly as without it.
      const bool window_misses =
          i + r < splash_low_i || i - r > splash_high_i || j + r < splash_low_j || j - r > splash_high_j;
      if (window_misses) CHECK(masked.gamma2[k] == clean.gamma2[k]);
    }
  const std::vector<VortexCore> cores = find_vortex_cores(plane, masked, {}, {});
  REQUIRE(cores.size() == 1);
  // The core stops at the splash: a masked cell has Gamma2 = 0 and cannot be in it (58 cells against 71).
  const std::vector<VortexCore> clean_cores =
      find_vortex_cores(testing::lamb_oseen_plane(n, n, cell, {vortex}), clean, {}, {});
  WARN("splash: core of " << cores[0].n_cells << " cells (clean " << clean_cores[0].n_cells << "), centre error "
                          << distance(cores[0].centre, vortex.centre) / cell << " cells, circulation "
                          << cores[0].circulation << " (clean " << clean_cores[0].circulation << ")");
  CHECK(cores[0].n_cells < clean_cores[0].n_cells);
  CHECK(std::isfinite(cores[0].circulation));
  // The windows beside the splash see the vortex from one side, which pulls the |Gamma1| peak (0.47 cells
  // measured); still within a cell.
  CHECK(distance(cores[0].centre, vortex.centre) < cell);
}

TEST_CASE("the gas plane masks a column where any cell is at or below the void threshold", "[unit][diagnostics]") {
  // 3 x 2 cells, two through the thickness: the velocity is the thickness mean of the face averages.
  const StaggeredGrid grid = StaggeredGrid::box({3, 2, 2}, {{0.003, 0.002, 0.002}});
  flow::FlowState state(grid, 101325.0, 1.2);
  for (double& value : state.velocity[Axis::x].values) value = 2.0;
  for_each_interior(state.velocity[Axis::y].layout,
                    [&](const Index3& face) { state.velocity[Axis::y](face) = face[2]; });
  state.void_fraction({1, 0, 1}) = 0.95;  // at the threshold: masked (eps must exceed it)
  state.void_fraction({2, 1, 0}) = 0.5;
  const VortexPlane plane = gas_plane(grid, state, 0.95);
  CHECK(plane.is_gas == std::vector<char>{1, 0, 1, 1, 1, 0});
  // u_y = k on the faces of layer k: layers 0 and 1 average to 0.5 exactly.
  CHECK(plane.velocity[plane.at(0, 0)] == PlaneVector{2.0, 0.5});
  // Cell centres from the grid's origin and spacing, to round-off.
  CHECK(plane.centre(2, 1)[0] == approx(0.0025, 1e-15, 0.0));
  CHECK(plane.centre(2, 1)[1] == approx(0.0015, 1e-15, 0.0));
}

TEST_CASE("with a surface threshold the gas plane keeps only the cells above the bed surface", "[unit][diagnostics]") {
  // 2 x 6 cells of 1 mm: a bed (eps 0.5) in rows 0-3 with a bubble (eps 1) at row 1 of column 0, gas
  // above. The bubble passes the eps mask but lies below the surface; the freeboard rows stay gas.
  const StaggeredGrid grid = StaggeredGrid::box({2, 6, 1}, {{0.002, 0.006, 0.001}});
  flow::FlowState state(grid, 101325.0, 1.2);
  for_each_interior(state.void_fraction.layout,
                    [&](const Index3& c) { state.void_fraction(c) = c[1] <= 3 ? 0.5 : 1.0; });
  state.void_fraction({0, 1, 0}) = 1.0;
  // Column 1's surface at eps 0.8 lies 0.3/0.5 of a cell above row 3's centre, at 4.1 mm: row 4's
  // centre (4.5 mm) is above it.
  const VortexPlane everywhere = gas_plane(grid, state, 0.95);
  const VortexPlane freeboard = gas_plane(grid, state, 0.95, 0.8);
  CHECK(everywhere.is_gas == std::vector<char>{0, 0, 1, 0, 0, 0, 0, 0, 1, 1, 1, 1});
  CHECK(freeboard.is_gas == std::vector<char>{0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1});
}
