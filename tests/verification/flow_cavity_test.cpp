// Lid-driven square cavity at Re = 100 and Re = 400 against the centre-line velocities of Ghia, Ghia &
// Shin (1982), J. Comput. Phys. 48, 387-411, Tables I and II (129 x 129 multigrid solution).
//
// A unit square [0, 1]^2 of incompressible gas (rho = 1 kg/m^3, mu = 1/Re Pa s), no-slip walls, the lid
// y = 1 sliding at U = 1 m/s along x; one cell through the thickness between free-slip z walls, so the
// flow is two-dimensional. The steady Navier-Stokes equations rho u.grad u = -grad p + mu lap u, div u = 0
// are reached in one backward-Euler step of 1e12 s (1/(1 + lambda dt) leaves nothing of the start), which
// SIMPLEC converges in a few hundred outer iterations; marching with finite steps of 2 to 10 s took 4 to
// 8 times more outer iterations in all, because each step needs a hundred or more. The computed u (on
// x-faces) and v (on y-faces) are interpolated bilinearly to Ghia's stations on x = 0.5 and y = 0.5; with
// an even cell count x = 0.5 is a column of x-faces and y = 0.5 a row of y-faces, and the mirror ghosts
// put the wall velocity exactly on the wall. The requirement is max |computed - Ghia| < 0.02 U.
//
// Grids (the smallest that pass with a margin of about two, van Leer convection): Re = 100 on 32 x 32,
// Re = 400 on 56 x 56. Measured (Release, one core):
//   Re = 100, 32 x 32: max |du| = 0.0040, max |dv| = 0.0070 (24 x 24: 0.0042, 0.0041; 64 x 64: 0.0045,
//   0.0083), 202 outer iterations, 0.5 s;
//   Re = 400, 56 x 56: max |du| = 0.0088, max |dv| = 0.0095 (32 x 32: 0.030, 0.035; 48 x 48: 0.013,
//   0.014; 64 x 64: 0.0065, 0.0063), 307 outer iterations, 2.7 s;
// the file takes 3 to 6 s on two shared cores.
// At Re = 100 the deviation grows slightly with refinement because Ghia's own table is about 3 % low in
// |v| there: the grid-converged minimum of v on y = 0.5 is -0.2538 (Botella & Peyret 1998, Comput. Fluids
// 27, 421; Marchi et al. 2009 - quoted from public validation scripts, not from the papers), Ghia's
// -0.24533, ours on 64 x 64 -0.2526 at Ghia's station x = 0.8047.
//
// Transcription guards (Ghia, Ghia & Shin 1982): the Re = 100 u value at y = 0.1719 is the majority
// -0.10150 (one transcription has -0.10372). The trapezoidal integral of Ghia's v over Table II's own
// stations must be small (-0.0004 at Re = 100, -0.0070 at Re = 400: the quadrature error of gaps 0.3
// wide; a public erratum with mismatched stations gave -0.095) and equal to that of the computed v
// sampled at the same stations, whose quadrature error is the same; the discrete flux of the computed
// solution through its row of y-faces at y = 0.5 is zero to round-off.
// One station is left out of the 0.02 requirement: Re = 400, x = 0.9063, v = -0.23827. Every public
// transcription has it, it breaks the smooth run of its neighbours (-0.22847 at 0.9453, -0.44993 at
// 0.8594), and the computed value is -0.375, -0.377, -0.379 on 48, 56, 64 cells; we take it for a
// misprint of the table, not a feature of the flow. The test checks that the computed value stays well
// below it, so the exclusion is noticed if it ever stops being needed.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "support/approx.hpp"
#include "support/lid_driven_cavity.hpp"

using namespace freeboard;
using namespace freeboard::flow;
using freeboard::testing::approx;

namespace {

constexpr int n_stations = 17;
using Stations = std::array<double, n_stations>;

// y of Table I (u on x = 0.5) and x of Table II (v on y = 0.5), from the lid or the right wall down.
constexpr Stations u_stations = {1.0000, 0.9766, 0.9688, 0.9609, 0.9531, 0.8516, 0.7344, 0.6172, 0.5000,
                                 0.4531, 0.2813, 0.1719, 0.1016, 0.0703, 0.0625, 0.0547, 0.0000};
constexpr Stations v_stations = {1.0000, 0.9688, 0.9609, 0.9531, 0.9453, 0.9063, 0.8594, 0.8047, 0.5000,
                                 0.2344, 0.2266, 0.1563, 0.0938, 0.0781, 0.0703, 0.0625, 0.0000};

struct GhiaTable {
  double reynolds_number;
  Stations u;                               // u / U on x = 0.5 at u_stations
  Stations v;                               // v / U on y = 0.5 at v_stations
  std::optional<int> misprinted_v_station;  // index into v_stations, checked apart (header)
};

// Ghia, Ghia & Shin (1982), Tables I and II, columns Re = 100 and Re = 400.
const GhiaTable ghia_re100{100.0,
                           {1.0, 0.84123, 0.78871, 0.73722, 0.68717, 0.23151, 0.00332, -0.13641, -0.20581, -0.21090,
                            -0.15662, -0.10150, -0.06434, -0.04775, -0.04192, -0.03717, 0.0},
                           {0.0, -0.05906, -0.07391, -0.08864, -0.10313, -0.16914, -0.22445, -0.24533, 0.05454, 0.17527,
                            0.17507, 0.16077, 0.12317, 0.10890, 0.10091, 0.09233, 0.0},
                           std::nullopt};
const GhiaTable ghia_re400{400.0,
                           {1.0, 0.75837, 0.68439, 0.61756, 0.55892, 0.29093, 0.16256, 0.02135, -0.11477, -0.17119,
                            -0.32726, -0.24299, -0.14612, -0.10338, -0.09266, -0.08186, 0.0},
                           {0.0, -0.12146, -0.15663, -0.19254, -0.22847, -0.23827, -0.44993, -0.38598, 0.05186, 0.30174,
                            0.30203, 0.28124, 0.22965, 0.20920, 0.19713, 0.18360, 0.0},
                           5};

using testing::cavity_size;
using testing::lid_speed;

// Bilinear interpolation of a velocity component to (x, y) in the z = 0 layer, over the stored faces
// (ghosts included, so that a mirror ghost puts the wall velocity on the wall) [m/s].
double interpolate(const FaceField& field, const StaggeredGrid& grid, double x, double y) {
  const std::array<double, 2> point = {x, y};
  std::array<int, 2> lower{};
  std::array<double, 2> weight{};
  for (int d = 0; d < 2; ++d) {
    const Axis axis = all_axes[d];
    // Faces of the component's own axis sit on cell edges, the others at cell centres.
    const double shift = axis == field.normal ? 0.0 : 0.5;
    const double position = (point[d] - grid.origin[d]) / grid.spacing_along(axis) - shift;
    lower[d] = std::clamp(static_cast<int>(std::floor(position)), -1, field.layout.interior_along(axis) - 1);
    weight[d] = position - lower[d];
  }
  auto at = [&](int di, int dj) { return field(Index3{lower[0] + di, lower[1] + dj, 0}); };
  return (1.0 - weight[1]) * ((1.0 - weight[0]) * at(0, 0) + weight[0] * at(1, 0)) +
         weight[1] * ((1.0 - weight[0]) * at(0, 1) + weight[0] * at(1, 1));
}

// Trapezoidal integral over stations listed from 1 down to 0.
double trapezoid(const Stations& stations, const Stations& values) {
  double integral = 0.0;
  for (int s = 0; s + 1 < n_stations; ++s)
    integral += 0.5 * (values[s] + values[s + 1]) * (stations[s] - stations[s + 1]);
  return integral;
}

void check_against_ghia(const GhiaTable& table, int n) {
  const testing::CavitySolution solution = testing::solve_lid_driven_cavity(n, table.reynolds_number);
  const FaceField& u = solution.state.velocity[Axis::x];
  const FaceField& v = solution.state.velocity[Axis::y];
  INFO("Re = " << table.reynolds_number << " on " << n << " x " << n << " cells, " << solution.outer_iterations
               << " outer iterations, " << solution.seconds << " s");

  double largest_u_deviation = 0.0;
  double largest_v_deviation = 0.0;
  Stations sampled_v{};
  for (int s = 0; s < n_stations; ++s) {
    const double computed_u = interpolate(u, solution.grid, 0.5 * cavity_size, u_stations[s] * cavity_size);
    const double computed_v = interpolate(v, solution.grid, v_stations[s] * cavity_size, 0.5 * cavity_size);
    sampled_v[s] = computed_v;
    largest_u_deviation = std::max(largest_u_deviation, std::fabs(computed_u - table.u[s] * lid_speed));
    if (table.misprinted_v_station == s) continue;
    largest_v_deviation = std::max(largest_v_deviation, std::fabs(computed_v - table.v[s] * lid_speed));
  }
  WARN("Re = " << table.reynolds_number << ", " << n << " x " << n << ": max |u - u_Ghia| = " << largest_u_deviation
               << ", max |v - v_Ghia| = " << largest_v_deviation << " (of U), " << solution.outer_iterations
               << " outer iterations, " << solution.seconds << " s");
  // Ghia's table is itself about 0.01 U from the grid-converged solution at Re = 100 (header); 0.02 U is
  // the requirement, and the grids are chosen to meet it by a factor of about two.
  CHECK(largest_u_deviation < 0.02 * lid_speed);
  CHECK(largest_v_deviation < 0.02 * lid_speed);

  if (table.misprinted_v_station) {
    const int s = *table.misprinted_v_station;
    INFO("the misprinted station x = " << v_stations[s] << ": computed v = " << sampled_v[s]);
    // The computed value lies 0.14 U below the table's, on the smooth run from the neighbours (-0.377
    // against -0.238); if it ever came within 0.1 U, the exclusion would need a second look.
    CHECK(sampled_v[s] < table.v[s] * lid_speed - 0.1 * lid_speed);
  }

  // Mass through the row of y-faces at y = 0.5: the closed cavity conserves it to round-off, because the
  // last pressure correction of the direct solve leaves every cell balanced (observed 1e-17 m^2/s).
  double row_flux = 0.0;
  for (int i = 0; i < n; ++i) row_flux += v(Index3{i, n / 2, 0}) * solution.grid.spacing_along(Axis::x);
  CHECK(row_flux == approx(0.0, 1e-10 * lid_speed, 0.0));

  // Transcription guard: Ghia's v table carries (almost) no net flux across y = 0.5. The trapezoids over
  // gaps up to 0.3 wide leave 0.007 U L at Re = 400; the mismatched table of the erratum gave 0.095.
  const double table_integral = trapezoid(v_stations, table.v) * lid_speed * cavity_size;
  const double sampled_integral = trapezoid(v_stations, sampled_v) * cavity_size;
  INFO("trapezoid of v on y = 0.5: Ghia " << table_integral << ", computed " << sampled_integral);
  CHECK(table_integral == approx(0.0, 0.02 * lid_speed * cavity_size, 0.0));
  // The computed v sampled at the same stations has the same quadrature error, so the two agree to the
  // deviation itself over the unit width (observed 0.0004 at Re = 100; 0.006 at Re = 400, all of it
  // from the misprinted station).
  CHECK(table_integral == approx(sampled_integral, 0.01 * lid_speed * cavity_size, 0.0));
}

}  // namespace

TEST_CASE("lid-driven cavity at Re = 100 matches Ghia et al. (1982) on 32 x 32 cells", "[flow][verification]") {
  check_against_ghia(ghia_re100, 32);
}

TEST_CASE("lid-driven cavity at Re = 400 matches Ghia et al. (1982) on 56 x 56 cells", "[flow][verification]") {
  check_against_ghia(ghia_re400, 56);
}
