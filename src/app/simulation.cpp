// Simulation: see simulation.hpp.
#include "app/simulation.hpp"

#include <cmath>

#include "app/case_to_dem.hpp"

namespace freeboard::app {

namespace {

// The pressure the hydrostatic start is anchored at: the first outlet's, else the standard atmosphere.
double reference_pressure(const flow::BoundarySet& boundaries) {
  for (const Axis axis : all_axes)
    for (const flow::Side side : {flow::Side::low, flow::Side::high})
      if (boundaries.at(axis, side).kind == flow::BoundaryKind::outlet) return boundaries.at(axis, side).pressure;
  return 101325.0;
}

}  // namespace

StaggeredGrid gas_grid_from(const casefile::CaseConfig& config) {
  return StaggeredGrid::box(config.flow.cells, config.domain.size);
}

Simulation::Simulation(const casefile::CaseConfig& config, dem::Particles particles) {
  const dem::DemSettings dem_settings = dem_settings_from(config);
  if (config.run.model == casefile::Model::dem) {
    m_dem_only = std::make_unique<dem::DemSolver>(dem_settings, std::move(particles));
    m_step_length = config.run.time_step;
    return;
  }
  // The case check holds flow.time_step to a whole number of DEM steps.
  const int dem_steps = int(std::lround(config.flow.time_step / config.run.time_step));
  const StaggeredGrid grid = gas_grid_from(config);
  m_coupled = std::make_unique<CoupledSolver>(dem_settings, std::move(particles), grid, config.gas, config.boundaries,
                                              config.flow.settings, config.coupling, dem_steps);
  m_coupled->initialise(flow::hydrostatic_pressure(grid, config.gas, config.boundaries, dem_settings.gravity,
                                                   reference_pressure(config.boundaries)));
  m_step_length = m_coupled->flow_time_step();
}

std::optional<CoupledStepReport> Simulation::step() {
  if (m_coupled) return m_coupled->step();
  m_dem_only->step();
  return std::nullopt;
}

}  // namespace freeboard::app
