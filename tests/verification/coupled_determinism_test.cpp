// The coupled step is deterministic: the same bed, case and thread count give bitwise the same particles
// and gas (the deposits sum per-thread copies in thread order, the DEM loop is coloured, the gas solve
// is serial).
#include <omp.h>

#include <algorithm>

#include "run/coupled_solver.hpp"
#include "support/approx.hpp"

using namespace freeboard;

namespace {

struct Outcome {
  std::vector<Vec3> positions;
  std::vector<double> pressure;
  double largest_speed = 0.0;
};

Outcome run_jetted_box() {
  const double width = 8 * 3.3e-3, depth = 9.6e-3, height = 16 * 3.6e-3, diameter = 1.2e-3, spacing = 1.3e-3;
  dem::Particles particles;
  dem::ParticleId id = 0;
  for (int j = 0; j < 10; ++j)
    for (int k = 0; k < 7; ++k)
      for (int i = 0; i < 20; ++i)
        particles.add(id++, 0, 0.5 * diameter, dem::sphere_mass(0.5 * diameter, 2600.0),
                      {{(i + 0.5) * spacing, (j + 0.5) * spacing + 1e-4, (k + 0.5) * spacing + 0.2e-3}});
  particles.allocate_history();
  dem::DemSettings dem_settings;
  dem_settings.domain_size = {{width, height, depth}};
  const StaggeredGrid grid = StaggeredGrid::box({8, 16, 1}, dem_settings.domain_size);
  flow::BoundarySet boundaries;
  flow::BoundaryCondition& inflow = boundaries.at(Axis::y, flow::Side::low);
  inflow.kind = flow::BoundaryKind::inflow;
  inflow.segments.push_back({Vec3{}, Vec3{{1.0, 0.0, 1.0}}, 0.7, 0.0, 0.0});
  inflow.segments.push_back({Vec3{{3 * 3.3e-3, 0.0, 0.0}}, Vec3{{5 * 3.3e-3, 0.0, 1.0}}, 4.0, 0.0, 0.0});
  boundaries.at(Axis::y, flow::Side::high).kind = flow::BoundaryKind::outlet;
  const flow::GasProperties gas;
  run::CoupledSolver solver(dem_settings, std::move(particles), grid, gas, boundaries, flow::FlowSettings{},
                            coupling::CouplingSettings{}, 40);
  solver.initialise(flow::hydrostatic_pressure(grid, gas, boundaries, dem_settings.gravity, 101325.0));
  for (int step = 0; step < 20; ++step) solver.step();
  double largest_speed = 0.0;
  for (const Vec3& velocity : solver.dem().particles().velocity)
    largest_speed = std::max(largest_speed, norm(velocity));
  return {solver.dem().particles().position, solver.gas().state().pressure.values, largest_speed};
}

}  // namespace

TEST_CASE("two coupled runs on two threads are bitwise identical", "[coupling][verification]") {
  omp_set_num_threads(2);
  const Outcome first = run_jetted_box();
  const Outcome second = run_jetted_box();
  CHECK(first.positions == second.positions);
  CHECK(first.pressure == second.pressure);
  // The jet and the settling have set the particles moving: the comparison is not of a resting bed.
  CHECK(first.largest_speed > 0.005);  // free fall alone would give g t = 0.02 m/s after 2 ms
}
