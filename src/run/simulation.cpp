// Simulation: see simulation.hpp.
#include "run/simulation.hpp"

#include <chrono>
#include <cmath>

#include "run/case_to_dem.hpp"
#include "core/wall_clock.hpp"

namespace freeboard::run {

namespace {

// The pressure the hydrostatic start is anchored at: the first outlet's, else the standard atmosphere.
double reference_pressure(const flow::BoundarySet& boundaries) {
  for (const Axis axis : all_axes)
    for (const flow::Side side : {flow::Side::low, flow::Side::high})
      if (boundaries.at(axis, side).kind == flow::BoundaryKind::outlet) return boundaries.at(axis, side).pressure;
  return 101325.0;
}

// The interior pressure at the start: flow.initial_pressure everywhere when set, else hydrostatic.
CellField initial_pressure(const casefile::CaseConfig& config, const StaggeredGrid& grid, const Vec3& gravity) {
  if (config.flow.initial_pressure > 0.0) return CellField(grid, config.flow.initial_pressure);
  return flow::hydrostatic_pressure(grid, config.gas, config.boundaries, gravity,
                                    reference_pressure(config.boundaries));
}

}  // namespace

StaggeredGrid gas_grid_from(const casefile::CaseConfig& config) {
  return StaggeredGrid::box(config.flow.cells, config.domain.size);
}

Simulation::Simulation(const casefile::CaseConfig& config, dem::Particles particles) {
  const dem::DemSettings dem_settings = dem_settings_from(config);
  if (config.run.model == casefile::Model::dem) {
    m_dem_only = std::make_unique<dem::DemSolver>(dem_settings, std::move(particles));
    m_dem_only->record_force_parts(config.output.particle_forces);
    m_step_length = config.run.time_step;
    return;
  }
  // The case check holds flow.time_step to a whole number of DEM steps.
  const int dem_steps = int(std::lround(config.flow.time_step / config.run.time_step));
  const StaggeredGrid grid = gas_grid_from(config);
  m_coupled = std::make_unique<CoupledSolver>(dem_settings, std::move(particles), grid, config.gas, config.boundaries,
                                              config.flow.settings, config.coupling, dem_steps);
  m_coupled->initialise(initial_pressure(config, grid, dem_settings.gravity), config.flow.initial_velocity);
  m_coupled->dem().record_force_parts(config.output.particle_forces);
  m_step_length = m_coupled->flow_time_step();
  if (config.averages.start_time < config.run.end_time)
    m_averages = std::make_unique<diagnostics::TimeAverages>(grid, config.averages.start_time);
  if (config.bubbles.interval > 0.0) {
    m_bubble_tracker = std::make_unique<diagnostics::BubbleTracker>();
    m_bubble_interval = config.bubbles.interval;
    m_bubble_threshold = config.bubbles.threshold;
  }
  if (config.tracers.empty()) return;

  std::vector<std::string> names;
  std::vector<double> diffusivities;
  std::vector<CellField> initial;
  for (const casefile::TracerConfig& tracer : config.tracers) {
    names.push_back(tracer.name);
    diffusivities.push_back(tracer.diffusivity);
    initial.emplace_back(grid, tracer.initial_mass_fraction);
    m_injections.push_back(tracer.injections);
    m_inflow_mass_fraction.emplace_back(grid, 0.0);
  }
  const std::array<bool, 3> periodic = {config.boundaries.is_periodic(Axis::x), config.boundaries.is_periodic(Axis::y),
                                        config.boundaries.is_periodic(Axis::z)};
  m_tracers = std::make_unique<scalar::TracerTransport>(grid, periodic, config.tracer_settings, std::move(names),
                                                        std::move(diffusivities));
  m_tracers->initialise(m_coupled->gas().state().void_density, initial);
}

Simulation::~Simulation() = default;

LoopStepReport Simulation::step() {
  LoopStepReport report;
  if (!m_coupled) {
    m_dem_only->step();
    return report;
  }
  report.coupled = m_coupled->step();
  if (m_tracers) {
    const auto start = std::chrono::steady_clock::now();
    const flow::FlowState& gas = m_coupled->gas().state();
    // The gas boundary velocities of the step are those at t^(n+1) (flow/gas_solver.hpp): so is the injection.
    for (std::size_t k = 0; k < m_injections.size(); ++k)
      scalar::fill_inflow_mass_fraction(m_coupled->gas().grid(), m_injections[k], gas.time, m_inflow_mass_fraction[k]);
    report.tracers = m_tracers->step(m_step_length, gas.mass_flux, gas.void_density, m_inflow_mass_fraction);
    report.tracer_seconds = seconds_since(start);
  }
  const flow::FlowState& gas = m_coupled->gas().state();
  if (m_averages) m_averages->add_sample(gas.time, m_step_length, gas, m_coupled->dem().particles());
  if (m_bubble_tracker) {
    const double frames = gas.time / m_bubble_interval;
    if (std::fabs(frames - std::round(frames)) * m_bubble_interval < 0.5 * m_step_length) {
      report.bubbles = diagnostics::measure_bubble_frame(gas.time, m_coupled->gas().grid(), gas.void_fraction,
                                                         m_bubble_threshold, *m_bubble_tracker);
    }
  }
  return report;
}

}  // namespace freeboard::run
