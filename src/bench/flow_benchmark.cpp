// flow_benchmark: the bed-like void fraction and drag, the timed flow steps and the key=value report.
#include "bench/flow_benchmark.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/build_info.hpp"
#include "casefile/default_boundaries.hpp"
#include "core/error.hpp"
#include "flow/gas_solver.hpp"

namespace freeboard::bench {

namespace {

constexpr double width = 0.2001, height = 0.5328, depth = 0.0096;
constexpr double minimum_fluidisation_velocity = 0.665;  // superficial [m/s], docs/model.md §23
constexpr double bed_void_fraction = 0.42, bed_height = 0.2, bubble_radius = 0.025, bubble_speed = 0.5;
constexpr double particle_diameter = 1.2e-3;
constexpr double time_step = 1e-4;  // docs/model.md §18
constexpr int warm_up_steps = 50;

// The case files' default set (the reference bed's distributor, orifice, outlet and walls), with the
// jet ramped in over 5 ms.
flow::BoundarySet reference_boundaries() {
  flow::BoundarySet boundaries = casefile::default_boundaries({{width, height, depth}});
  boundaries.at(Axis::y, flow::Side::low).segments.at(1).ramp_time = 5e-3;
  return boundaries;
}

// The bed with its rising bubble at `time`.
CellField bed_void_fraction_at(const StaggeredGrid& grid, double time) {
  const double cycle = (bed_height + 2.0 * bubble_radius) / bubble_speed;
  const double centre_y = bubble_radius + bubble_speed * std::fmod(time, cycle) - bubble_radius;
  CellField void_fraction(grid, 1.0);
  for_each_interior(void_fraction.layout, [&](const Index3& cell) {
    const Vec3 at = grid.cell_centre(cell);
    // A surface smoothed over about two cells.
    const double surface = 0.5 * (1.0 + std::tanh((at[1] - bed_height) / 0.005));
    double eps = bed_void_fraction + (1.0 - bed_void_fraction) * surface;
    const double distance = std::hypot(at[0] - 0.5 * width, at[1] - centre_y);
    const double hole = 0.5 * (1.0 - std::tanh((distance - bubble_radius) / 0.004));
    eps += (1.0 - eps) * hole;
    void_fraction(cell) = eps;
  });
  return void_fraction;
}

// Ergun-form beta [kg/(m^3 s)] at void fraction eps with the slip U_mf / eps.
double ergun_beta(double eps, const flow::GasProperties& gas, double density) {
  const double solids = 1.0 - eps;
  const double slip = minimum_fluidisation_velocity / eps;
  return 150.0 * solids * solids * gas.viscosity / (eps * particle_diameter * particle_diameter) +
         1.75 * solids * density * slip / particle_diameter;
}

void set_interphase(flow::InterphaseMomentum& interphase, const CellField& void_fraction, const StaggeredGrid& grid,
                    const flow::GasProperties& gas) {
  const double density = gas.density_at(101325.0);
  for (Axis axis : all_axes) {
    FaceField& beta = interphase.implicit_coefficient[axis];
    for_each_interior(beta.layout, [&](const Index3& face) {
      const int a = index(axis);
      const Index3 below = shifted(face, axis, -1);
      const bool inside = face[a] > 0 && face[a] < grid.n_cells[a];
      const double eps = inside ? 0.5 * (void_fraction(below) + void_fraction(face)) : 1.0;
      beta(face) = ergun_beta(eps, gas, density);
    });
  }
}

// Throws CaseError naming `flag` unless `value` is empty or one of `allowed`.
void check_choice(const std::string& flag, const std::string& value, std::initializer_list<const char*> allowed) {
  bool is_allowed = value.empty();
  std::string list;
  for (const char* choice : allowed) {
    is_allowed = is_allowed || value == choice;
    list += std::string(list.empty() ? "'" : ", '") + choice + "'";
  }
  FREEBOARD_CHECK(is_allowed, CaseError, "command line: " << flag << " = '" << value << "': must be one of " << list);
}

// The FlowSettings defaults with the choices of the command line.
flow::FlowSettings settings_from(const FlowBenchmarkOptions& options) {
  flow::FlowSettings settings;
  check_choice("--linear-solver", options.linear_solver, {"automatic", "direct", "iterative"});
  check_choice("--coupling", options.coupling, {"simple", "simplec"});
  check_choice("--freeze-pressure-matrix", options.freeze_pressure_matrix, {"on", "off"});
  if (options.linear_solver == "automatic") settings.linear_solver = flow::LinearSolverKind::automatic;
  if (options.linear_solver == "direct") settings.linear_solver = flow::LinearSolverKind::direct;
  if (options.linear_solver == "iterative") settings.linear_solver = flow::LinearSolverKind::iterative;
  if (options.coupling == "simple") settings.coupling = flow::PressureCoupling::simple;
  if (options.coupling == "simplec") settings.coupling = flow::PressureCoupling::simplec;
  if (!options.freeze_pressure_matrix.empty()) settings.freeze_pressure_matrix = options.freeze_pressure_matrix == "on";
  if (options.velocity_relaxation > 0.0) settings.velocity_relaxation = options.velocity_relaxation;
  if (options.pressure_relaxation > 0.0) settings.pressure_relaxation = options.pressure_relaxation;
  return settings;
}

// Wall times [s], iterations summed and the largest Courant number and residual over the timed steps.
struct FlowTotals {
  double total = 0.0, momentum_assembly = 0.0, momentum_solve = 0.0, pressure_assembly = 0.0, pressure_solve = 0.0;
  double iterations = 0.0, linear_iterations = 0.0, courant = 0.0, mass_residual = 0.0;
  int most_iterations = 0;

  void add(const flow::FlowStepReport& report) {
    total += report.total_seconds;
    momentum_assembly += report.momentum_assembly_seconds;
    momentum_solve += report.momentum_solve_seconds;
    pressure_assembly += report.pressure_assembly_seconds;
    pressure_solve += report.pressure_solve_seconds;
    iterations += report.outer_iterations;
    linear_iterations += report.linear_iterations;
    most_iterations = std::max(most_iterations, report.outer_iterations);
    courant = std::max(courant, report.courant_number);
    mass_residual = std::max(mass_residual, report.final_mass_residual);
  }
};

void print_step(std::int64_t step, const flow::FlowStepReport& report) {
  std::printf(
      "flow_step=%lld time_s=%.6g outer_iterations=%d mass_residual=%.3g momentum_residual=%.3g "
      "final_mass_residual=%.3g courant=%.3f ms=%.3f\n",
      static_cast<long long>(step), step * time_step, report.outer_iterations, report.mass_residual,
      report.momentum_residual, report.final_mass_residual, report.courant_number, 1e3 * report.total_seconds);
}

// The key=value record: the build, the problem, the settings and the per-step averages.
void print_record(const StaggeredGrid& grid, const flow::FlowSettings& settings, std::int64_t n_steps,
                  const FlowTotals& totals) {
  const double n = double(n_steps);
  std::printf("benchmark=flow\ngit_hash=%s\nbuild_flags=%s\n", build_info().git_hash.c_str(),
              build_info().build_flags.c_str());
  const char* solver_names[] = {"automatic", "direct", "iterative"};
  std::printf("cells=%ld\ngrid=61x148x1\nsteps=%lld\ntime_step_s=%.4g\nlinear_solver=%s\ncoupling=%s\n",
              grid.n_cells_total(), static_cast<long long>(n_steps), time_step,
              solver_names[static_cast<int>(settings.linear_solver)],
              settings.coupling == flow::PressureCoupling::simple ? "simple" : "simplec");
  std::printf("velocity_relaxation=%.3g\npressure_relaxation=%.3g\nfreeze_pressure_matrix=%d\n",
              settings.velocity_relaxation, settings.pressure_relaxation, int(settings.freeze_pressure_matrix));
  std::printf("ms_per_step=%.3f\nouter_iterations_per_step=%.2f\nmost_outer_iterations=%d\n", 1e3 * totals.total / n,
              totals.iterations / n, totals.most_iterations);
  std::printf("linear_iterations_per_step=%.1f\n", totals.linear_iterations / n);
  std::printf("ms_momentum_assembly=%.3f\nms_momentum_solve=%.3f\nms_pressure_assembly=%.3f\nms_pressure_solve=%.3f\n",
              1e3 * totals.momentum_assembly / n, 1e3 * totals.momentum_solve / n, 1e3 * totals.pressure_assembly / n,
              1e3 * totals.pressure_solve / n);
  std::printf("mass_tolerance=%.3g\nlargest_final_mass_residual=%.3g\nlargest_courant=%.3f\n", settings.mass_tolerance,
              totals.mass_residual, totals.courant);
}

}  // namespace

int run_flow_benchmark(const FlowBenchmarkOptions& options) {
  // 1. The settings, the reference bed's grid and boundaries, and the gas at hydrostatic rest.
  const flow::FlowSettings settings = settings_from(options);
  const StaggeredGrid grid = StaggeredGrid::box({61, 148, 1}, Vec3{{width, height, depth}});
  const flow::GasProperties gas;
  const flow::BoundarySet boundaries = reference_boundaries();
  const Vec3 gravity{{0.0, -9.81, 0.0}};
  flow::GasSolver solver(grid, gas, boundaries, settings, gravity);
  solver.initialise(flow::hydrostatic_pressure(grid, gas, boundaries, gravity, 101325.0),
                    bed_void_fraction_at(grid, 0.0));
  flow::InterphaseMomentum interphase(grid);

  // 2. The warm-up steps, then the timed ones.
  FlowTotals totals;
  const std::int64_t n_steps = warm_up_steps + options.steps;
  for (std::int64_t step = 1; step <= n_steps; ++step) {
    const CellField void_fraction = bed_void_fraction_at(grid, step * time_step);
    set_interphase(interphase, void_fraction, grid, gas);
    const flow::FlowStepReport report = solver.step(time_step, void_fraction, interphase);
    if (step <= warm_up_steps) continue;
    if (options.log_steps) print_step(step, report);
    totals.add(report);
    if (!options.quiet && step % 50 == 0)
      std::fprintf(stderr, "bench flow: step %lld, %d outer iterations, %.2f ms\n", static_cast<long long>(step),
                   report.outer_iterations, 1e3 * report.total_seconds);
  }
  // 3. The record.
  print_record(grid, settings, options.steps, totals);
  return 0;
}

}  // namespace freeboard::bench
