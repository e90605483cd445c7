// One sphere settling in still gas reaches the terminal velocity of the drag law.
//
// A 0.3 mm glass sphere (2600 kg/m^3) falls from rest through air at rest in a 5 m column; the gas is
// the hydrostatic state of the solver (eps = 1, not stepped: still gas). The particle equation of the
// reference paper (eq. 1), m dv/dt = -V_p grad p + K (u - v) + m g with grad p = rho g, settles where
// K(eps = 1, v_t) v_t = (m - rho V_p) g: Stokes drag would give 7.1 m/s, the inertial corrections of
// every law bring it to 2.2-2.3 m/s (Re about 43), and the laws differ by 3-8 %. The coupling stage sets the forcing every 20 DEM steps
// (a flow interval of 1 ms) and the DEM integrates it with the particle's current velocity, as in a
// coupled run. After 1.5 s (about eight relaxation times v_t/g) the speed must be within 2 % of the
// value the selected law predicts (found by bisection of the balance above).
#include <omp.h>

#include <cmath>
#include <numbers>

#include "coupling/interphase_exchange.hpp"
#include "dem/dem_solver.hpp"
#include "flow/gas_solver.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using freeboard::testing::approx;

namespace {

constexpr double diameter = 0.3e-3, solid_density = 2600.0, column_height = 5.0;

double predicted_terminal_velocity(coupling::DragLaw law, const flow::GasProperties& gas, double gas_density) {
  const double volume = std::numbers::pi / 6.0 * diameter * diameter * diameter;
  const double net_weight = (solid_density - gas_density) * volume * 9.81;
  double low = 0.0, high = 100.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (low + high);
    const double drag = coupling::particle_drag_coefficient(law, 1.0, mid, diameter, gas_density, gas.viscosity) * mid;
    (drag < net_weight ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

double simulated_terminal_velocity(coupling::DragLaw law, double& gas_density) {
  const StaggeredGrid grid = StaggeredGrid::box({2, 500, 1}, Vec3{{0.02, column_height, 0.0096}});
  flow::BoundarySet boundaries;
  boundaries.at(Axis::y, flow::Side::high).kind = flow::BoundaryKind::outlet;
  const flow::GasProperties gas;
  const Vec3 gravity{{0.0, -9.81, 0.0}};
  flow::GasSolver still_gas(grid, gas, boundaries, flow::FlowSettings{}, gravity);
  still_gas.initialise(flow::hydrostatic_pressure(grid, gas, boundaries, gravity, 101325.0), CellField(grid, 1.0));
  gas_density = still_gas.state().density({0, 250, 0});

  dem::DemSettings settings;
  // A DEM box just wider than the particle: its neighbour cells then number thousands, not millions
  // (the particle is alone; the gas grid, 20 mm wide, is independent of the DEM box).
  settings.domain_size = {{1e-3, column_height, 1e-3}};
  settings.time_step = 5e-5;  // no contacts: the step only has to resolve the drag time v_t/g = 0.2 s
  dem::Particles particles;
  particles.add(0, 0, 0.5 * diameter, dem::sphere_mass(0.5 * diameter, solid_density),
                {{0.5e-3, column_height - 0.1, 0.5e-3}});
  particles.allocate_history();
  dem::DemSolver dem_solver(settings, std::move(particles));

  coupling::CouplingSettings coupling_settings;
  coupling_settings.drag_law = law;
  const coupling::InterphaseExchange exchange(grid, boundaries, coupling_settings, settings.gravity);
  const int steps_per_interval = 20, intervals = 1500;
  for (int interval = 0; interval < intervals; ++interval) {
    exchange.gas_to_particles(still_gas.state(), gas, dem_solver.particles());
    for (int k = 0; k < steps_per_interval; ++k) dem_solver.step();
  }
  return -dem_solver.particles().velocity[0][1];
}

}  // namespace

TEST_CASE("a sphere settling in still gas reaches the drag law's terminal velocity", "[coupling][verification]") {
  // One particle: OpenMP's per-step fork and join would cost more than the step itself.
  omp_set_num_threads(1);
  for (coupling::DragLaw law :
       {coupling::DragLaw::beetstra, coupling::DragLaw::gidaspow, coupling::DragLaw::di_felice}) {
    double gas_density = 0.0;
    const double simulated = simulated_terminal_velocity(law, gas_density);
    const double predicted = predicted_terminal_velocity(law, flow::GasProperties{}, gas_density);
    INFO("law " << static_cast<int>(law) << ": simulated " << simulated << " m/s, predicted " << predicted << " m/s");
    // The laws differ by 3-8 %, so 0.5 % is used: the exponential approach
    // leaves e^-8 ~ 3e-4 and the drag coefficient held over 1 ms intervals adds less (1.5e-4 measured).
    CHECK(simulated == approx(predicted, 0.0, 0.005));
    CHECK(predicted > 1.5);  // inertial regime: far from the 7.1 m/s of pure Stokes drag
    CHECK(predicted < 3.0);
  }
}
