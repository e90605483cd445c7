// Decay of the two-dimensional Taylor-Green vortex in a periodic box: the order of the spatial error,
// the kinetic-energy decay rate, and the symmetry between u and v.
//
// In [0, 2 pi]^2, periodic along x and y (one cell through the thickness between free-slip z walls), the
// incompressible Navier-Stokes equations with kinematic viscosity nu = mu / rho have the exact solution
//   u = U sin x cos y F(t),   v = -U cos x sin y F(t),   F(t) = exp(-2 nu t),
//   p = p0 + (rho U^2 / 4)(cos 2x + cos 2y) F(t)^2
// (Taylor & Green 1937; e.g. Kim & Moin 1985, J. Comput. Phys. 59, 308, sec. 4): the convective term
// u.grad u is the gradient -grad p / rho, so convection, pressure and viscosity are all exercised; the
// kinetic energy decays as exp(-4 nu t). With U = 1 m/s and nu = 0.1 m^2/s the convective term is ten
// times the viscous one (Re = U / (nu k) = 10 for the wavenumber k = 1).
// The run starts from the exact velocity on the faces and the exact pressure in the cells, and marches
// to t = 1 s (the amplitude falls to 0.82) with BDF2 (backward Euler for the first step) at a Courant
// number U dt / dx of 0.42 on every grid, so dt shrinks with dx. The time error does not pollute the
// spatial order: halving dt on 32 cells changes the error by 1 to 10 %. Van Leer convection is tested,
// as the cases use it; it falls to upwind at extrema of the convected component, but there the jumps it
// clips are O(dx^2) and the few faces concerned do not lower the global order (upwind gives 0.80 here).
//
// Measured, L-infinity error of u and v at t = 1 s on 16, 32, 64 cells (Release, one core; 3 s in all
// unloaded, up to 12 s on two shared cores): 6.31e-3, 8.73e-4, 1.19e-4 of U, orders 2.85 and 2.88.
// The convective error is small and falls at about 3 on these grids, towards the viscous floor of the
// MAC Laplacian, amplitude error 2 nu t dx^2 / 12 (1.3e-4 U on 64 cells), which makes the asymptotic
// order 2: hence the window [1.8, 3.2] for the order. This test found a seam defect: the TVD correction
// was dropped on momentum CV faces whose far-upwind node lay beyond the ghost layer across a periodic
// side (first-order there, errors 1.21e-2, 3.04e-3, 7.40e-4 and a 5 % u/v asymmetry); the last test
// case guards the fix through the u/v symmetry.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "flow/boundary_fill.hpp"
#include "flow/mass_flux.hpp"
#include "support/approx.hpp"
#include "support/flow_builders.hpp"

using namespace freeboard;
using namespace freeboard::flow;
using freeboard::testing::approx;

namespace {

constexpr double box_size = 2.0 * std::numbers::pi;  // [m]
constexpr double speed = 1.0;                        // U [m/s]
constexpr double density = 1.0;                      // rho [kg/m^3]
constexpr double kinematic_viscosity = 0.1;          // nu [m^2/s]
constexpr double end_time = 1.0;                     // [s]
constexpr int steps_on_16_cells = 6;                 // Courant number U dt / dx = 0.42, kept on every grid

// Exact velocity component along `axis` at `point` and `time` [m/s].
double exact_velocity(Axis axis, const Vec3& point, double time) {
  const double decay = std::exp(-2.0 * kinematic_viscosity * time);
  const double x = point[0];
  const double y = point[1];
  if (axis == Axis::x) return speed * std::sin(x) * std::cos(y) * decay;
  if (axis == Axis::y) return -speed * std::cos(x) * std::sin(y) * decay;
  return 0.0;
}

// Exact pressure at `point` and `time`, with p0 = 0 [Pa].
double exact_pressure(const Vec3& point, double time) {
  const double decay = std::exp(-4.0 * kinematic_viscosity * time);
  return 0.25 * density * speed * speed * (std::cos(2.0 * point[0]) + std::cos(2.0 * point[1])) * decay;
}

// Calls visit(axis, face) for the in-plane faces that are unknowns: the last face of a periodic axis is
// the image of the first and is skipped.
template <class Visit>
void for_each_distinct_face(const FlowState& state, int n, Visit&& visit) {
  for (Axis axis : {Axis::x, Axis::y})
    for_each_interior(state.velocity[axis].layout, [&](const Index3& face) {
      if (face[index(axis)] < n) visit(axis, face);
    });
}

// Kinetic energy sum (rho / 2) u_a^2 V over the faces of each in-plane axis [J].
double kinetic_energy(const FlowState& state, const StaggeredGrid& grid, int n) {
  double energy = 0.0;
  for_each_distinct_face(state, n, [&](Axis axis, const Index3& face) {
    energy += 0.5 * density * state.velocity[axis](face) * state.velocity[axis](face) * grid.cell_volume();
  });
  return energy;
}

struct DecayResult {
  std::array<double, 2> largest_error{};  // L-infinity error of u and v at end_time [m/s]
  double energy_ratio = 0.0;              // E(end_time) / E(0)
};

// The vortex on n x n cells, marched to end_time.
DecayResult decay_vortex(int n, TvdLimiter convection = TvdLimiter::van_leer) {
  const StaggeredGrid grid = StaggeredGrid::box({n, n, 1}, Vec3{{box_size, box_size, box_size / n}});
  BoundarySet boundaries = testing::closed_box();
  testing::make_periodic(boundaries, Axis::x);
  testing::make_periodic(boundaries, Axis::y);
  boundaries.at(Axis::z, Side::low).slip = WallSlip::free_slip;
  boundaries.at(Axis::z, Side::high).slip = WallSlip::free_slip;

  FlowSettings settings = testing::tight_settings();
  settings.convection = convection;
  settings.time_scheme = TimeScheme::bdf2;
  settings.coupling = PressureCoupling::simplec;
  // 1e-7 leaves the errors unchanged in four digits against 1e-8 (and 1e-6), at fewer outer iterations.
  settings.mass_tolerance = 1e-7;
  settings.momentum_tolerance = 1e-7;
  settings.max_outer_iterations = 500;

  GasSolver solver(grid, testing::incompressible_gas(kinematic_viscosity * density, density), boundaries, settings,
                   Vec3{});
  CellField pressure(grid, 0.0);
  for_each_interior(pressure.layout,
                    [&](const Index3& cell) { pressure(cell) = exact_pressure(grid.cell_centre(cell), 0.0); });
  solver.initialise(pressure, testing::uniform_cells(grid, 1.0));

  // initialise() starts at rest: put the exact velocity on the faces, then make the ghosts, the mass
  // fluxes and both earlier time levels consistent with it (the first step is backward Euler).
  FlowState& state = solver.state();
  for (Axis axis : all_axes)
    for_each_interior(state.velocity[axis].layout, [&](const Index3& face) {
      state.velocity[axis](face) = exact_velocity(axis, grid.face_centre(axis, face), 0.0);
    });
  fill_velocity_ghosts(state.velocity, boundaries);
  compute_mass_fluxes(state, grid, boundaries);
  state.previous_velocity = state.velocity;
  state.before_previous_velocity = state.velocity;

  const double initial_energy = kinetic_energy(state, grid, n);
  const int n_steps = steps_on_16_cells * n / 16;
  const double time_step = end_time / n_steps;
  const InterphaseMomentum no_exchange(grid);
  const CellField void_fraction = testing::uniform_cells(grid, 1.0);
  for (int s = 0; s < n_steps; ++s) solver.step(time_step, void_fraction, no_exchange);

  DecayResult result;
  for_each_distinct_face(state, n, [&](Axis axis, const Index3& face) {
    const double exact = exact_velocity(axis, grid.face_centre(axis, face), end_time);
    double& largest = result.largest_error[index(axis)];
    largest = std::max(largest, std::fabs(state.velocity[axis](face) - exact));
  });
  result.energy_ratio = kinetic_energy(state, grid, n) / initial_energy;
  return result;
}

}  // namespace

TEST_CASE("Taylor-Green vortex: the error falls at second order, the energy as exp(-4 nu t)", "[flow][verification]") {
  const std::array<int, 3> cells = {16, 32, 64};
  std::vector<DecayResult> results;
  for (int n : cells) results.push_back(decay_vortex(n));
  auto largest_error = [](const DecayResult& result) {
    return std::max(result.largest_error[0], result.largest_error[1]);
  };

  for (std::size_t level = 1; level < cells.size(); ++level) {
    const double coarse = largest_error(results[level - 1]);
    const double fine = largest_error(results[level]);
    const double order = std::log(coarse / fine) / std::log(double(cells[level]) / cells[level - 1]);
    WARN("Taylor-Green, " << cells[level - 1] << " -> " << cells[level] << " cells: max error " << coarse << " -> "
                          << fine << " m/s, observed order " << order);
    // At least second order: 1.8 excludes a first-order term anywhere in the interior (upwind convection
    // gives 0.8). Above, 3.2 leaves room for the pre-asymptotic 2.9 of a seam-free solver (header).
    CHECK(order >= 1.8);
    CHECK(order <= 3.2);
  }

  // The finest error is a small fraction of U: 0.012 % measured; 5e-4 fails the seam defect (0.074 %).
  CHECK(largest_error(results.back()) < 5e-4 * speed);

  // Kinetic energy: E(t) / E(0) = exp(-4 nu t) = 0.670. On 64 cells it is 8e-5 high relative (9e-4 low
  // on 32 cells); 1e-3 bounds that with margin, while upwind convection's numerical viscosity
  // U dx / 2 ~ nu would make it 11 % low on 32 cells.
  const double exact_ratio = std::exp(-4.0 * kinematic_viscosity * end_time);
  WARN("Taylor-Green, " << cells.back() << " cells: E(t)/E(0) = " << results.back().energy_ratio << ", exact "
                        << exact_ratio);
  CHECK(results.back().energy_ratio == approx(exact_ratio, 0.0, 1e-3));
  // Decay rate -ln(E(t)/E(0)) / t against 4 nu: 0.1 % bounds the measured 0.02 %.
  const double decay_rate = -std::log(results.back().energy_ratio) / end_time;
  CHECK(decay_rate == approx(4.0 * kinematic_viscosity, 0.0, 1e-3));
}

TEST_CASE("Taylor-Green vortex: u and v have the same error (periodic seam keeps its TVD correction)",
          "[flow][verification]") {
  // u and v see the same problem turned by 90 degrees and shifted by half a period, and the stencil is
  // written once for all axes, so their errors agree up to the outer-iteration tolerance (1e-7
  // measured). With the TVD correction lost at a periodic seam they differed by 5 % on 16 cells.
  const DecayResult result = decay_vortex(16);
  CHECK(result.largest_error[1] == approx(result.largest_error[0], 0.0, 1e-5));
}

TEST_CASE("Taylor-Green vortex: the Barton limiter and upwind convection have their orders", "[flow][verification]") {
  // Barton must be second order too (2.51 measured on 16 -> 32 cells); first-order upwind must not be
  // (0.80 measured): the pair shows the limiter choice reaches the momentum convection.
  auto order_between_16_and_32 = [](TvdLimiter convection) {
    const DecayResult coarse = decay_vortex(16, convection), fine = decay_vortex(32, convection);
    const double coarse_error = std::max(coarse.largest_error[0], coarse.largest_error[1]);
    const double fine_error = std::max(fine.largest_error[0], fine.largest_error[1]);
    return std::log2(coarse_error / fine_error);
  };
  const double barton = order_between_16_and_32(TvdLimiter::barton);
  const double upwind = order_between_16_and_32(TvdLimiter::upwind);
  INFO("observed orders: Barton " << barton << ", upwind " << upwind);
  CHECK(barton >= 1.8);
  CHECK(upwind < 1.2);
}
