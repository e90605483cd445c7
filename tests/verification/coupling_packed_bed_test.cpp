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
//
// The force balance of the same column with the layers 1.2 mm apart (three per cell row, eps 0.584,
// bed up to 64.8 mm): the gas force on all particles must equal the pressure drop from the inflow face
// to the top row times the cross-section, less the gas weight, plus the gas's loss of momentum flux,
// to 0.1 % at the three velocities; so must each face row's share of it (the particles' forces split
// with the face kernel) against its own drop, the inflow's half row included. The first row's drop and
// the pressure force per particle on the two lowest layers must equal their interior values to 0.1 %.
// The momentum flux alone is 0.1-0.25 % of the drop, and the inflow face handled as an interior one
// put 5 % too much force on the bed (the lowest layers +49 % and +25 %), so each bound can fail.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "coupling/drag_law.hpp"
#include "coupling/interphase_exchange.hpp"
#include "coupling/kernel_weights.hpp"
#include "flow/gas_solver.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using freeboard::testing::approx;

namespace {

constexpr double diameter = 1.2e-3, spacing = 1.32e-3;
constexpr int lower_row = 4, upper_row = 15;

// 54 layers of 15 x 7 particles, `vertical_spacing` [m] apart, from the distributor up. With
// `small_diameter` > 0 the odd layers through the depth hold spheres of that diameter, so that every
// cell has the same bidisperse mix (4 layers of `diameter`, 3 of the small).
dem::Particles lattice_bed(double vertical_spacing, double small_diameter) {
  dem::Particles particles;
  dem::ParticleId id = 0;
  for (int j = 0; j < 54; ++j)
    for (int k = 0; k < 7; ++k)
      for (int i = 0; i < 15; ++i) {
        const double d = k % 2 == 1 && small_diameter > 0.0 ? small_diameter : diameter;
        particles.add(id++, k % 2, 0.5 * d, dem::sphere_mass(0.5 * d, 2600.0),
                      {{(i + 0.5) * spacing, (j + 0.5) * vertical_spacing,
                        (k + 0.5) * spacing + 0.5 * (0.0096 - 7 * spacing)}});
      }
  return particles;
}

struct Measurement {
  double measured_gradient;   // (p_lower - p_upper) / distance - rho g [Pa/m]
  double predicted_gradient;  // beta U / eps^2 at the mean eps [Pa/m]
  double void_fraction;
};

// The column with its bed, run to the steady plug flow.
struct SteadyColumn {
  StaggeredGrid grid = StaggeredGrid::box({6, 40, 1}, Vec3{{6 * 3.3e-3, 40 * 3.6e-3, 9.6e-3}});
  flow::BoundarySet boundaries;
  flow::GasProperties gas;
  Vec3 gravity{{0.0, -9.81, 0.0}};
  coupling::CouplingSettings settings;
  dem::Particles particles;
  flow::InterphaseMomentum interphase{grid};
  CellField void_fraction{grid, 1.0};

  SteadyColumn(coupling::DragLaw law, double superficial_velocity, double vertical_spacing = spacing,
               double small_diameter = 0.0)
      : particles(lattice_bed(vertical_spacing, small_diameter)) {
    for (Axis axis : {Axis::x, Axis::z})
      for (flow::Side side : {flow::Side::low, flow::Side::high})
        boundaries.at(axis, side).slip = flow::WallSlip::free_slip;
    flow::BoundaryCondition& inflow = boundaries.at(Axis::y, flow::Side::low);
    inflow.kind = flow::BoundaryKind::inflow;
    inflow.segments.push_back({Vec3{}, Vec3{{1.0, 0.0, 1.0}}, superficial_velocity, 0.0, 0.0});
    boundaries.at(Axis::y, flow::Side::high).kind = flow::BoundaryKind::outlet;
    settings.drag_law = law;
  }
};

// Runs `column` to its steady state in `solver` and leaves the particles' forcing of that state.
void run_to_steady_state(SteadyColumn& column, const coupling::InterphaseExchange& exchange, flow::GasSolver& solver) {
  exchange.deposit_void_fraction(column.particles, column.void_fraction);
  solver.initialise(flow::hydrostatic_pressure(column.grid, column.gas, column.boundaries, column.gravity, 101325.0),
                    column.void_fraction);
  // The gas relaxes in eps rho / beta ~ 1e-4 s; 40 implicit steps of 1 ms reach the steady state, the
  // drag coefficients following the slip at every step.
  for (int step = 0; step < 40; ++step) {
    exchange.gas_to_particles(solver.state(), column.gas, column.particles);
    exchange.particles_to_gas(column.particles, column.interphase);
    solver.step(1e-3, column.void_fraction, column.interphase);
  }
  exchange.gas_to_particles(solver.state(), column.gas, column.particles);
}

// The measured and predicted pressure gradients; `small_diameter` as in lattice_bed. A mixture's
// prediction is that of a bed of its Sauter mean diameter <d> = sum d^3 / sum d^2, which the
// polydisperse Beetstra drag (K_i proportional to d_i^2 / <d>) gives exactly.
Measurement measure(coupling::DragLaw law, double superficial_velocity, double small_diameter = 0.0) {
  SteadyColumn column(law, superficial_velocity, spacing, small_diameter);
  const coupling::InterphaseExchange exchange(column.grid, column.boundaries, column.settings, column.gravity);
  flow::GasSolver solver(column.grid, column.gas, column.boundaries, flow::FlowSettings{}, column.gravity);
  run_to_steady_state(column, exchange, solver);
  const StaggeredGrid& grid = column.grid;
  const flow::GasProperties& gas = column.gas;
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

// The gas force on the bed against the pressure drop, for the whole column and each row of it.
struct ForceBalance {
  double bed_force_ratio;           // sum_i F_y / ((p_inflow - p_top) A - gas weight)
  double largest_row_mismatch;      // largest |F_row / (dp_row A - gas weight of the row) - 1| inside the bed
  double first_row_drop_ratio;      // (p_0 - p_1) / mean interior drop per row
  double bottom_layer_pressure[2];  // -V_p dp/dy on lattice layers 0 and 1 / its mean over layers 10-40
};

// Row means over the six columns of a cell field.
std::vector<double> row_means(const CellField& field, int rows) {
  std::vector<double> mean(rows, 0.0);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < 6; ++i) mean[j] += field({i, j, 0}) / 6.0;
  return mean;
}

ForceBalance force_balance(double superficial_velocity) {
  const double vertical_spacing = 1.2e-3;
  // Three layers per cell row, 1.2 mm apart: every face, the inflow face with the layers mirrored
  // about it included, then sees the same layers, so the rows' shares differ by round-off, not by
  // how the 1.32 mm layers of the other test fall across the 3.6 mm rows (+-0.2 % at the inflow).
  SteadyColumn column(coupling::DragLaw::beetstra, superficial_velocity, vertical_spacing);
  const coupling::InterphaseExchange exchange(column.grid, column.boundaries, column.settings, column.gravity);
  flow::GasSolver solver(column.grid, column.gas, column.boundaries, flow::FlowSettings{}, column.gravity);
  run_to_steady_state(column, exchange, solver);
  const StaggeredGrid& grid = column.grid;
  const int rows = grid.n_cells[1];
  const double dy = grid.spacing_along(Axis::y), area = 6 * grid.face_area(Axis::y), g = 9.81;
  const std::vector<double> p = row_means(solver.state().pressure, rows);
  const std::vector<double> eps = row_means(solver.state().void_fraction, rows);
  const std::vector<double> rho = row_means(solver.state().density, rows);
  // The bed is uniform down to the distributor, so its pressure is linear there: the inflow-face
  // pressure is the extrapolation of the first two rows.
  const double p_inflow = p[0] + 0.5 * (p[0] - p[1]);

  // Each particle's force split over the face rows with the face kernel; gas weight per row.
  const coupling::KernelWeights faces = coupling::KernelWeights::for_faces(grid, column.boundaries, Axis::y);
  const FaceField layout(grid, Axis::y, 0.0);
  std::vector<double> row_force(rows + 1, 0.0);
  std::vector<double> layer_pressure(54, 0.0);
  double bed_force = 0.0;
  const dem::Particles& particles = column.particles;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const dem::LinearForcing& forcing = particles.forcing;
    const double force =
        forcing.coefficient[i] * (forcing.velocity[i][1] - particles.velocity[i][1]) + forcing.force[i][1];
    bed_force += force;
    const coupling::NodeWeights weights = faces.at(particles.position[i]);
    for (int k = 0; k < weights.n_nodes; ++k)
      row_force[(weights.offset[k] - layout.layout.offset({0, 0, 0})) / layout.layout.stride(Axis::y)] +=
          weights.weight[k] * force;
    layer_pressure[static_cast<int>(particles.position[i][1] / vertical_spacing)] += forcing.force[i][1] / (15 * 7);
  }
  double gas_weight = 0.0;  // from the inflow face to the top cell centre, per area [Pa]
  for (int j = 0; j < rows; ++j) gas_weight += (j == rows - 1 ? 0.5 : 1.0) * eps[j] * rho[j] * g * dy;

  ForceBalance balance;
  // Steady plug flow: the gas leaves slower than it came in (U/eps in the bed, U above it), and that
  // momentum flux, rho U^2 (1/eps - 1) = 0.1 Pa at 0.4 m/s (0.2 % of the drop), is the gas's too.
  const double mass_flux = rho[0] * superficial_velocity;  // per area [kg/(m^2 s)]
  const double momentum_flux_change = mass_flux * superficial_velocity * (1.0 / eps[0] - 1.0 / eps[rows - 1]);
  balance.bed_force_ratio = bed_force / ((p_inflow - p[rows - 1] - gas_weight + momentum_flux_change) * area);
  balance.largest_row_mismatch = 0.0;
  // Face rows 0 (the inflow's half row) to 14; above, the rows' particles take part of their gradient
  // from across the bed surface (at 64.8 mm, face row 18) and the split by rows is no longer the drop's.
  for (int f = 0; f <= 14; ++f) {
    const double drop = f == 0 ? p_inflow - p[0] : p[f - 1] - p[f];
    const double weight =
        f == 0 ? 0.5 * eps[0] * rho[0] * g * dy : 0.5 * (eps[f - 1] * rho[f - 1] + eps[f] * rho[f]) * g * dy;
    balance.largest_row_mismatch =
        std::max(balance.largest_row_mismatch, std::fabs(row_force[f] / ((drop - weight) * area) - 1.0));
  }
  double interior_drop = 0.0;
  for (int j = 5; j < 15; ++j) interior_drop += (p[j] - p[j + 1]) / 10.0;
  balance.first_row_drop_ratio = (p[0] - p[1]) / interior_drop;
  double interior_layer = 0.0;
  for (int layer = 10; layer <= 40; ++layer) interior_layer += layer_pressure[layer] / 31.0;
  for (int layer : {0, 1}) balance.bottom_layer_pressure[layer] = layer_pressure[layer] / interior_layer;
  return balance;
}

}  // namespace

TEST_CASE("a fixed packed bed has the drag law's pressure drop at three velocities", "[coupling][verification]") {
  for (coupling::DragLaw law : {coupling::DragLaw::beetstra, coupling::DragLaw::gidaspow})
    for (double velocity : {0.2, 0.4, 0.6}) {
      const Measurement m = measure(law, velocity);
      INFO("law " << static_cast<int>(law) << ", U = " << velocity << " m/s: eps " << m.void_fraction << ", measured "
                  << m.measured_gradient << " Pa/m, predicted " << m.predicted_gradient << " Pa/m");
      // A 3 % bound would pass; measured within 0.1 % (the void fraction ripples slightly across the
      // lattice-to-cell mismatch), while Beetstra and Ergun differ by 2-10 % here: 1 % tells them apart.
      CHECK(m.measured_gradient == approx(m.predicted_gradient, 0.0, 0.01));
      // The lattice void fraction, smoothed by the kernel, in the measurement band.
      CHECK(m.void_fraction == approx(0.6214, 0.002, 0.0));
    }
}

TEST_CASE("the gas force on a fixed packed bed equals its pressure drop, for the bed and each row",
          "[coupling][verification]") {
  for (double velocity : {0.2, 0.4, 0.6}) {
    const ForceBalance balance = force_balance(velocity);
    INFO("U = " << velocity << " m/s: sum F / (dp A) " << balance.bed_force_ratio << ", largest row mismatch "
                << balance.largest_row_mismatch << ", first drop / interior drop " << balance.first_row_drop_ratio
                << ", pressure force on layers 0 and 1 / interior " << balance.bottom_layer_pressure[0] << " "
                << balance.bottom_layer_pressure[1]);
    CHECK(balance.bed_force_ratio == approx(1.0, 0.0, 1e-3));
    CHECK(balance.largest_row_mismatch < 1e-3);
    CHECK(balance.first_row_drop_ratio == approx(1.0, 0.0, 1e-3));
    CHECK(balance.bottom_layer_pressure[0] == approx(1.0, 0.0, 1e-3));
    CHECK(balance.bottom_layer_pressure[1] == approx(1.0, 0.0, 1e-3));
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
