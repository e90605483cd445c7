// Pressure drop across a fixed packed bed against the drag law at the measured void fraction.
//
// 5,670 of the paper's 1.2 mm particles, fixed on a simple cubic lattice of spacing 1.32 mm with seven
// layers through the 9.6 mm depth (eps = 1 - 7 (pi/6) d^3 / (1.32^2 mm^2 x 9.6 mm) = 0.621), fill the lower 71 mm of a 19.8 mm x 144 mm x 9.6 mm column on
// the paper's cells (3.3 x 3.6 mm), free-slip walls, gas blown in at the bottom, outlet on top. In the
// steady plug flow the gas momentum (model A) gives
//   -dp/dy = beta(eps, U/eps) U / eps^2 + rho g,
// with beta from the selected law at the local void fraction. Over the middle of the bed (cell rows
// 4-15, away from the distributor and the smoothed surface) the measured drop, less the gas weight, must
// match that prediction at the row-averaged measured void fraction within 3 % at three superficial
// velocities (0.2, 0.4 and 0.6 m/s) for Beetstra and for Ergun (the dense branch of Gidaspow). The
// coupling stages run as in a coupled step, with the particles at rest.
#include <cmath>
#include <numbers>

#include "coupling/drag_law.hpp"
#include "coupling/interphase_exchange.hpp"
#include "flow/gas_solver.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using freeboard::testing::approx;

namespace {

constexpr double diameter = 1.2e-3, spacing = 1.32e-3;
constexpr int lower_row = 4, upper_row = 15;

// The lattice bed; with `small_diameter` > 0 the odd layers through the depth hold spheres of that
// diameter, so that every cell has the same bidisperse mix (4 layers of `diameter`, 3 of the small).
dem::Particles lattice_bed(double small_diameter = 0.0) {
  dem::Particles particles;
  dem::ParticleId id = 0;
  for (int j = 0; j < 54; ++j)
    for (int k = 0; k < 7; ++k)
      for (int i = 0; i < 15; ++i) {
        const double d = k % 2 == 1 && small_diameter > 0.0 ? small_diameter : diameter;
        particles.add(id++, k % 2, 0.5 * d, dem::sphere_mass(0.5 * d, 2600.0),
                      {{(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing + 0.5 * (0.0096 - 7 * spacing)}});
      }
  return particles;
}

struct Measurement {
  double measured_gradient;   // (p_lower - p_upper) / distance - rho g [Pa/m]
  double predicted_gradient;  // beta U / eps^2 at the mean eps [Pa/m]
  double void_fraction;
};

// The measured and predicted pressure gradients; `small_diameter` as in lattice_bed. A mixture's
// prediction is that of a bed of its Sauter mean diameter <d> = sum d^3 / sum d^2, which the
// polydisperse Beetstra drag (K_i proportional to d_i^2 / <d>) gives exactly.
Measurement measure(coupling::DragLaw law, double superficial_velocity, double small_diameter = 0.0) {
  const StaggeredGrid grid = StaggeredGrid::box({6, 40, 1}, Vec3{{6 * 3.3e-3, 40 * 3.6e-3, 9.6e-3}});
  flow::BoundarySet boundaries;
  for (Axis axis : {Axis::x, Axis::z})
    for (flow::Side side : {flow::Side::low, flow::Side::high})
      boundaries.at(axis, side).slip = flow::WallSlip::free_slip;
  flow::BoundaryCondition& inflow = boundaries.at(Axis::y, flow::Side::low);
  inflow.kind = flow::BoundaryKind::inflow;
  inflow.segments.push_back({Vec3{}, Vec3{{1.0, 0.0, 1.0}}, superficial_velocity, 0.0, 0.0});
  boundaries.at(Axis::y, flow::Side::high).kind = flow::BoundaryKind::outlet;
  const flow::GasProperties gas;
  const Vec3 gravity{{0.0, -9.81, 0.0}};
  flow::GasSolver solver(grid, gas, boundaries, flow::FlowSettings{}, gravity);
  coupling::CouplingSettings settings;
  settings.drag_law = law;
  const coupling::InterphaseExchange exchange(grid, boundaries, settings);
  dem::Particles particles = lattice_bed(small_diameter);
  CellField void_fraction(grid, 1.0);
  exchange.deposit_void_fraction(particles, void_fraction);
  solver.initialise(flow::hydrostatic_pressure(grid, gas, boundaries, gravity, 101325.0), void_fraction);
  flow::InterphaseMomentum interphase(grid);
  // The gas relaxes in eps rho / beta ~ 1e-4 s; 40 implicit steps of 1 ms reach the steady state, the
  // drag coefficients following the slip at every step.
  for (int step = 0; step < 40; ++step) {
    exchange.gas_to_particles(solver.state(), gas, particles);
    exchange.particles_to_gas(particles, interphase);
    solver.step(1e-3, void_fraction, interphase);
  }
  const auto& state = solver.state();
  double p_lower = 0.0, p_upper = 0.0, eps_sum = 0.0, rho = 0.0;
  for (int i = 0; i < 6; ++i) {
    p_lower += state.pressure({i, lower_row, 0}) / 6.0;
    p_upper += state.pressure({i, upper_row, 0}) / 6.0;
    rho += state.density({i, (lower_row + upper_row) / 2, 0}) / 6.0;
    for (int j = lower_row; j <= upper_row; ++j) eps_sum += state.void_fraction({i, j, 0});
  }
  const double eps = eps_sum / (6.0 * (upper_row - lower_row + 1));
  const double distance = (upper_row - lower_row) * grid.spacing_along(Axis::y);
  Measurement result;
  result.void_fraction = eps;
  result.measured_gradient = (p_lower - p_upper) / distance - rho * 9.81;
  const double mean_diameter = small_diameter > 0.0
                                   ? (4.0 * std::pow(diameter, 3) + 3.0 * std::pow(small_diameter, 3)) /
                                         (4.0 * diameter * diameter + 3.0 * small_diameter * small_diameter)
                                   : diameter;
  result.predicted_gradient =
      coupling::interphase_coefficient(law, eps, superficial_velocity / eps, mean_diameter, rho, gas.viscosity) *
      superficial_velocity / (eps * eps);
  return result;
}

}  // namespace

TEST_CASE("a fixed packed bed has the drag law's pressure drop at three velocities", "[coupling][verification]") {
  for (coupling::DragLaw law : {coupling::DragLaw::beetstra, coupling::DragLaw::gidaspow})
    for (double velocity : {0.2, 0.4, 0.6}) {
      const Measurement m = measure(law, velocity);
      INFO("law " << static_cast<int>(law) << ", U = " << velocity << " m/s: eps " << m.void_fraction << ", measured "
                  << m.measured_gradient << " Pa/m, predicted " << m.predicted_gradient << " Pa/m");
      // The bound is 3 %; measured within 0.1 % (the void fraction ripples slightly across the
      // lattice-to-cell mismatch), while Beetstra and Ergun differ by 2-10 % here: 1 % tells them apart.
      CHECK(m.measured_gradient == approx(m.predicted_gradient, 0.0, 0.01));
      // The lattice void fraction, smoothed by the kernel, in the measurement band.
      CHECK(m.void_fraction == approx(0.6214, 0.002, 0.0));
    }
}

TEST_CASE("a fixed bidisperse packed bed has the pressure drop of the polydisperse Beetstra drag",
          "[coupling][verification]") {
  // 1.2 mm and 0.8 mm spheres on the same lattice: <d> = 1.1 mm, eps = 1 - (pi/6)(4 (1.2)^3 +
  // 3 (0.8)^3) mm^3 / (1.32^2 mm^2 x 9.6 mm) = 0.7356.
  const double eps = 1.0 - std::numbers::pi / 6.0 * (4.0 * std::pow(1.2e-3, 3) + 3.0 * std::pow(0.8e-3, 3)) /
                               (spacing * spacing * 0.0096);
  for (double velocity : {0.2, 0.6}) {
    const Measurement m = measure(coupling::DragLaw::beetstra, velocity, 0.8e-3);
    INFO("U = " << velocity << " m/s: eps " << m.void_fraction << ", measured " << m.measured_gradient
                << " Pa/m, predicted " << m.predicted_gradient << " Pa/m");
    // As for one size: 1 %. In the Stokes limit the particles' own diameters without the correction
    // would give a drop 3.1 % higher (sum x_i / d_i^2 times <d>^2 = 1.031), the mean diameter for every
    // particle 10.3 % higher (<d>^3 sum x_i / d_i^3 = 1.103), x_i the volume fractions of the sizes.
    CHECK(m.measured_gradient == approx(m.predicted_gradient, 0.0, 0.01));
    CHECK(m.void_fraction == approx(eps, 0.002, 0.0));
  }
}
