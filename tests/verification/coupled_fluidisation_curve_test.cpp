// A small bed's fluidisation curve: its packed branch, minimum fluidisation velocity and fluidised
// plateau.
//
// 3,000 of the paper's particles (1.2 mm, 2600 kg/m^3) are poured at random into a 16.5 mm x 9.6 mm
// column on the paper's cells and settled (DEM with background damping; a bed 30 mm high, solid
// fraction 0.60). Air is then blown through by the coupled model (CoupledSolver, Beetstra drag) at
// superficial velocities of 0.3, 0.45 and 0.6 m/s, each held for 40 ms, with the pressure drop averaged
// over the last 20 ms of each. The drop rises with U (viscous and inertial drag, fitted as a U + b U^2)
// and meets the buoyant weight over the cross-section, N m g (1 - rho/rho_p) / A, at a U_mf that must lie
// within 10 % of the drag law's: where sum_rows beta(eps_j, U/eps_j) U dy / eps_j^2 over the packed
// bed's void-fraction profile (as the gas sees it) equals the same weight. The walls are frictionless
// so that the weight is the gas-particle balance alone.
// Then 1.2 m/s (1.45 U_mf): the bed lifts and falls back as a piston with a period of about 0.2 s, and
// the drop averaged over 0.5 s (after 0.2 s) must equal the weight within 3 %. Every drop is read from
// the inflow face, the bottom cell's pressure extrapolated linearly from rows 0 and 1, which is where
// the half cell below the bottom cell centre puts it (docs/model.md §18): the gas force on the bed is
// that drop, and the particles below the cell centre take about 5 % of the weight, which the drop to
// the cell centre misses. About 2-3 % of the weight goes to the distributor in the landings of the slug
// (docs/fluidisation-plateau.md).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "run/coupled_solver.hpp"
#include "coupling/drag_law.hpp"
#include "dem/bed_measures.hpp"
#include "dem/filling.hpp"
#include "dem/settling.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using freeboard::testing::approx;

namespace {

constexpr double diameter = 1.2e-3, solid_density = 2600.0;
constexpr double width = 5 * 3.3e-3, depth = 9.6e-3, height = 30 * 3.6e-3;
constexpr int n_particles = 3000;
constexpr int n_columns = 5, n_rows = 30;

dem::DemSettings column_settings() {
  dem::DemSettings settings;
  settings.domain_size = {{width, height, depth}};
  settings.wall_contact.friction = 0.0;
  // t_c / 16 for k_n = 1000 N/m (the case files allow up to t_c / 10): half the paper's cost per
  // simulated second, so that the slugging fluidised state can be averaged over 250 ms.
  settings.time_step = 5e-6;
  return settings;
}

dem::Particles settled_bed() {
  const auto centres =
      dem::fill_positions({Vec3{}, {{width, 0.1, depth}}}, n_particles, diameter, 0.05, dem::FillPattern::random, 3);
  dem::Particles particles;
  for (std::size_t i = 0; i < centres.size(); ++i)
    particles.add(dem::ParticleId(i), 0, 0.5 * diameter, dem::sphere_mass(0.5 * diameter, solid_density), centres[i]);
  particles.allocate_history();
  dem::DemSolver solver(column_settings(), std::move(particles));
  dem::settle_bed(solver, 0.1, 0.5, 5e-3);
  dem::Particles bed = std::move(solver.particles());
  for (auto& v : bed.velocity) v = {};
  for (auto& w : bed.angular_velocity) w = {};
  bed.allocate_history();
  return bed;
}

}  // namespace

TEST_CASE("a small bed's packed branch meets its weight at the drag law's U_mf", "[coupling][verification]") {
  omp_set_num_threads(2);
  dem::Particles bed = settled_bed();
  const dem::BedMeasures measures = dem::measure_bed(bed, column_settings().domain_size, 3.0 * diameter);
  const double particle_mass = bed.mass[0];
  const flow::GasProperties gas;
  const double gas_density = gas.density_at(101325.0);
  const double area = width * depth;
  const double plateau = n_particles * particle_mass * 9.81 * (1.0 - gas_density / solid_density) / area;

  const StaggeredGrid grid = StaggeredGrid::box({n_columns, n_rows, 1}, column_settings().domain_size);
  flow::BoundarySet boundaries;
  boundaries.at(Axis::z, flow::Side::low).slip = flow::WallSlip::free_slip;
  boundaries.at(Axis::z, flow::Side::high).slip = flow::WallSlip::free_slip;
  flow::BoundaryCondition& inflow = boundaries.at(Axis::y, flow::Side::low);
  inflow.kind = flow::BoundaryKind::inflow;
  // Three packed levels, then the fluidised level: 1.45 U_mf, held 0.7 s (the bed slugs with a period
  // of about 0.2 s) and averaged over its last 0.5 s, about two and a half periods.
  const std::vector<double> velocities = {0.3, 0.45, 0.6, 1.2};
  // One segment per level, each switched on when its level begins (a later segment overrides the
  // earlier ones once started).
  const std::vector<double> holds = {0.04, 0.04, 0.04, 0.7}, windows = {0.02, 0.02, 0.02, 0.5};
  double level_start = 0.0;
  for (std::size_t level = 0; level < velocities.size(); ++level) {
    inflow.segments.push_back({Vec3{}, Vec3{{1.0, 0.0, 1.0}}, velocities[level], level_start, 0.0});
    level_start += holds[level];
  }
  boundaries.at(Axis::y, flow::Side::high).kind = flow::BoundaryKind::outlet;
  run::CoupledSolver solver(column_settings(), std::move(bed), grid, gas, boundaries, flow::FlowSettings{},
                            coupling::CouplingSettings{}, 20);
  solver.initialise(flow::hydrostatic_pressure(grid, gas, boundaries, column_settings().gravity, 101325.0));
  // The packed bed's void fraction as the gas sees it, row by row: the drag law's prediction integrates
  // over this profile (the kernel smooths the surface over about three cells).
  std::vector<double> row_void_fraction(n_rows, 0.0);
  for (int j = 0; j < n_rows; ++j)
    for (int i = 0; i < n_columns; ++i)
      row_void_fraction[j] += solver.gas().state().void_fraction({i, j, 0}) / n_columns;

  const int upper_row = 25;  // 90 mm: above the bed at every velocity
  // drops: between the bottom cell centre (dy/2 above the distributor) and row 25; inflow_drops: the
  // same with the bottom pressure extrapolated linearly from rows 0 and 1 to the inflow face, as a
  // manometer below the distributor would read it (the gas force on the particles in the bottom half
  // cell, about 5 % of the weight, acts below the bottom cell centre).
  std::vector<double> drops, inflow_drops;
  for (std::size_t level = 0; level < velocities.size(); ++level) {
    const int steps = int(std::lround(holds[level] / solver.flow_time_step()));
    const int first_sample = steps - int(std::lround(windows[level] / solver.flow_time_step()));
    double sum = 0.0, inflow_sum = 0.0;
    int samples = 0;
    for (int step = 0; step < steps; ++step) {
      solver.step();
      if (step < first_sample) continue;
      const flow::FlowState& state = solver.gas().state();
      double lower = 0.0, second = 0.0, upper = 0.0, density = 0.0;
      for (int i = 0; i < n_columns; ++i) {
        lower += state.pressure({i, 0, 0}) / n_columns;
        second += state.pressure({i, 1, 0}) / n_columns;
        upper += state.pressure({i, upper_row, 0}) / n_columns;
        density += state.density({i, upper_row, 0}) / n_columns;
      }
      sum += lower - upper - density * 9.81 * upper_row * grid.spacing_along(Axis::y);
      inflow_sum +=
          lower + 0.5 * (lower - second) - upper - density * 9.81 * (upper_row + 0.5) * grid.spacing_along(Axis::y);
      ++samples;
    }
    drops.push_back(sum / samples);
    inflow_drops.push_back(inflow_sum / samples);
    UNSCOPED_INFO("U = " << velocities[level] << " m/s: pressure drop " << drops.back() << " Pa, from the inflow face "
                         << inflow_drops.back() << " Pa (plateau " << plateau << " Pa)");
  }

  // The packed branch, least squares a U + b U^2 through the three lowest levels, meets the plateau at U_mf.
  double s22 = 0.0, s23 = 0.0, s24 = 0.0, s1 = 0.0, s2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double u = velocities[k];
    s22 += u * u, s23 += u * u * u, s24 += u * u * u * u, s1 += u * inflow_drops[k], s2 += u * u * inflow_drops[k];
  }
  const double determinant = s22 * s24 - s23 * s23;
  const double a = (s1 * s24 - s2 * s23) / determinant, b = (s22 * s2 - s23 * s1) / determinant;
  const double measured_minimum = (-a + std::sqrt(a * a + 4.0 * b * plateau)) / (2.0 * b);
  // The drag law's U_mf: where sum_rows beta(eps_j, U/eps_j) U dy / eps_j^2 over the packed profile
  // reaches the plateau (rows of eps = 1 add nothing).
  auto packed_drop = [&](double u) {
    double drop = 0.0;
    for (double eps : row_void_fraction)
      drop += coupling::interphase_coefficient(coupling::DragLaw::beetstra, eps, u / eps, diameter, gas_density,
                                               gas.viscosity) *
              u * grid.spacing_along(Axis::y) / (eps * eps);
    return drop;
  };
  double low = 0.01, high = 5.0;
  for (int k = 0; k < 100; ++k) {
    const double u = 0.5 * (low + high);
    (packed_drop(u) < plateau ? low : high) = u;
  }
  const double predicted_minimum = 0.5 * (low + high);
  INFO("bed solid fraction " << measures.solid_fraction << ", height " << measures.bed_height
                             << " m; U_mf from the curve " << measured_minimum << " m/s, from the law "
                             << predicted_minimum << " m/s");
  // Measured -0.25 %; the drops to the bottom cell centre would give +4.4 %, so 2 % tells where the
  // bed's drop is read.
  CHECK(measured_minimum == approx(predicted_minimum, 0.0, 0.02));
  // The packed levels are below the weight and rise with U.
  CHECK(inflow_drops[0] < inflow_drops[1]);
  CHECK(inflow_drops[1] < inflow_drops[2]);
  CHECK(inflow_drops[2] < plateau);
  // The fluidised plateau (within 3 %), read from the inflow face; measured 0.976 (0.922 at the
  // bottom cell centre).
  CHECK(inflow_drops[3] == approx(plateau, 0.0, 0.03));
}
