// Simulation: the model a case asks for, built from the case and advanced one time-loop step at a time.
//
// `run.model = "cfd-dem"` gives the coupled model (app/coupled_solver.hpp): one step is one gas step of
// K = flow.time_step / run.time_step DEM steps. `run.model = "dem"` gives the particles alone: one step
// is one DEM step. The time loop (app/case_run.cpp) and the checkpoints (app/run_checkpoint.hpp) see
// one interface for both, so that neither is written twice. The gas starts at rest with the discrete
// hydrostatic pressure anchored at the outlet's pressure (101325 Pa without an outlet) and the void
// fraction of the initial particles.
#pragma once

#include <memory>
#include <optional>

#include "app/coupled_solver.hpp"
#include "casefile/case_config.hpp"

namespace freeboard::app {

class Simulation {
 public:
  // Builds the model of `config` around `particles` (the initial bed, or a checkpoint's particles that
  // `restore_gas` and DemSolver::restore then complete); the gas, if any, starts as above.
  Simulation(const casefile::CaseConfig& config, dem::Particles particles);

  // One step of the time loop; the coupled report when the model has a gas phase.
  std::optional<CoupledStepReport> step();

  bool has_gas() const { return m_coupled != nullptr; }
  dem::DemSolver& dem() { return m_coupled ? m_coupled->dem() : *m_dem_only; }
  const dem::DemSolver& dem() const { return m_coupled ? m_coupled->dem() : *m_dem_only; }
  // The gas solver; only when has_gas().
  const flow::GasSolver& gas() const { return m_coupled->gas(); }
  // Replaces the gas state by a checkpointed one; only when has_gas().
  void restore_gas(flow::FlowState state) { m_coupled->gas().state() = std::move(state); }
  // Simulated time of one time-loop step [s].
  double step_length() const { return m_step_length; }
  double time() const { return dem().time(); }

 private:
  std::unique_ptr<CoupledSolver> m_coupled;
  std::unique_ptr<dem::DemSolver> m_dem_only;
  double m_step_length = 0.0;
};

// The gas grid of a case: flow.cells over the domain box.
StaggeredGrid gas_grid_from(const casefile::CaseConfig& config);

}  // namespace freeboard::app
