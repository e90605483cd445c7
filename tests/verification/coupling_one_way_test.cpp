// One-way coupling: a single sphere in a uniform upward stream reaches the terminal slip of the drag
// law while the gas stays uniform.
//
// A 0.3 mm glass sphere (2600 kg/m^3) starts at rest 2.9 m up a 3 m column through which an
// incompressible gas (1.1445 kg/m^3) rises at U = 1 m/s: inflow at the bottom, outlet at the top,
// free-slip walls, the gas started at U (flow.initial_velocity). With coupling.mode = "one-way" the gas
// sees no particle (eps = 1, no drag reaction), so the uniform stream is the gas's exact solution at
// every step, and the particle, under drag, buoyancy -V_p grad p = -rho V_p g and weight, settles at
// v = U - v_s with K(eps = 1, v_s) v_s = (rho_p - rho) V_p g: v_s = 2.2 m/s (Re about 43), so it falls
// at about 1.2 m/s. After 1.5 s (eight relaxation times) v must be within 0.5 % of v_s of that value, as
// in the still-gas test (coupling_terminal_velocity_test.cpp), and the gas velocity must be U on every
// face to the solver's tolerance.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "coupling/drag_law.hpp"
#include "run/coupled_solver.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using freeboard::testing::approx;

namespace {

constexpr double diameter = 0.3e-3, solid_density = 2600.0, stream = 1.0;
const Vec3 column{{0.02, 3.0, 0.0096}};

// The terminal slip v_s of the law at eps = 1, by bisection of the force balance.
double terminal_slip(coupling::DragLaw law, const flow::GasProperties& gas) {
  const double volume = M_PI / 6.0 * diameter * diameter * diameter;
  const double net_weight = (solid_density - gas.density) * volume * 9.81;
  double low = 0.0, high = 100.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (low + high);
    const double drag = coupling::particle_drag_coefficient(law, 1.0, mid, diameter, gas.density, gas.viscosity) * mid;
    (drag < net_weight ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

struct ColumnOutcome {
  double particle_velocity = 0.0;  // vertical [m/s]
  double particle_height = 0.0;    // [m]
  double largest_deviation = 0.0;  // of the gas velocity from the uniform stream, any face [m/s]
  bool is_void_fraction_one = true;
};

ColumnOutcome run_column(coupling::CouplingMode mode, int n_steps, const flow::GasProperties& gas) {
  const StaggeredGrid grid = StaggeredGrid::box({2, 60, 1}, column);
  flow::BoundarySet boundaries;
  for (const Axis axis : {Axis::x, Axis::z})
    for (const flow::Side side : {flow::Side::low, flow::Side::high})
      boundaries.at(axis, side).slip = flow::WallSlip::free_slip;
  flow::BoundaryCondition& inflow = boundaries.at(Axis::y, flow::Side::low);
  inflow.kind = flow::BoundaryKind::inflow;
  inflow.segments.push_back({Vec3{}, column, stream, 0.0, 0.0});
  boundaries.at(Axis::y, flow::Side::high).kind = flow::BoundaryKind::outlet;

  dem::DemSettings dem_settings;
  dem_settings.domain_size = column;
  dem_settings.time_step = 5e-5;  // no contacts: the step only resolves the drag time
  dem::Particles particles;
  particles.add(0, 0, 0.5 * diameter, dem::sphere_mass(0.5 * diameter, solid_density), {{0.01, 2.9, 0.0048}});
  particles.allocate_history();
  coupling::CouplingSettings coupling_settings;
  coupling_settings.mode = mode;
  run::CoupledSolver solver(dem_settings, std::move(particles), grid, gas, boundaries, flow::FlowSettings{},
                            coupling_settings, 20);
  solver.initialise(flow::hydrostatic_pressure(grid, gas, boundaries, dem_settings.gravity, 101325.0),
                    Vec3{{0.0, stream, 0.0}});
  for (int step = 0; step < n_steps; ++step) solver.step();

  ColumnOutcome outcome;
  outcome.particle_velocity = solver.dem().particles().velocity[0][1];
  outcome.particle_height = solver.dem().particles().position[0][1];
  const flow::FlowState& state = solver.gas().state();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j <= 60; ++j) {
      const double along = std::fabs(state.velocity[Axis::y]({i, j, 0}) - stream);
      outcome.largest_deviation = std::max(outcome.largest_deviation, along);
      if (j == 60) continue;
      outcome.largest_deviation =
          std::max(outcome.largest_deviation, std::fabs(state.velocity[Axis::x]({i + 1, j, 0})));
      if (state.void_fraction({i, j, 0}) != 1.0) outcome.is_void_fraction_one = false;
    }
  return outcome;
}

}  // namespace

TEST_CASE("with one-way coupling a sphere in a uniform stream reaches the terminal slip and the gas stays uniform",
          "[coupling][verification]") {
  omp_set_num_threads(1);  // one particle: the per-step fork and join would cost more than the step
  flow::GasProperties gas;
  gas.equation_of_state = flow::EquationOfState::incompressible;
  const ColumnOutcome one_way = run_column(coupling::CouplingMode::one_way, 1500, gas);
  const double slip = terminal_slip(coupling::DragLaw{}, gas);
  INFO("particle velocity " << one_way.particle_velocity << " m/s, terminal slip " << slip << " m/s");
  INFO("largest deviation of the gas velocity from the uniform stream " << one_way.largest_deviation << " m/s");
  CHECK(slip > 1.5);  // inertial regime, as in the still-gas test
  CHECK(one_way.particle_velocity == approx(stream - slip, 0.005 * slip, 0.0));
  CHECK(one_way.particle_height > 0.5);  // still inside the column
  // The gas: U on every y face, nothing across, eps = 1: the stream is exact (0 measured).
  CHECK(one_way.largest_deviation < 1e-9 * stream);
  CHECK(one_way.is_void_fraction_one);
  // Two-way, the same particle disturbs the gas (its volume and its drag reaction), so the check above
  // tells the modes apart.
  const ColumnOutcome two_way = run_column(coupling::CouplingMode::two_way, 50, gas);
  INFO("two-way: largest deviation " << two_way.largest_deviation << " m/s");
  CHECK(two_way.largest_deviation > 1e-9 * stream);
  CHECK_FALSE(two_way.is_void_fraction_one);
}
