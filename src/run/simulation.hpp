// Simulation: the model a case asks for, built from the case and advanced one time-loop step at a time.
//
// `run.model = "cfd-dem"` gives the coupled model (run/coupled_solver.hpp): one step is one gas step of
// K = flow.time_step / run.time_step DEM steps, followed by one step of the passive tracers of the
// case (src/scalar) with the gas step's converged face mass fluxes and its injection at t^(n+1).
// `run.model = "dem"` gives the particles alone: one step is one DEM step. The time loop
// (run/case_run.cpp) and the checkpoints (run/run_checkpoint.hpp) see one interface for both, so that
// neither is written twice. The gas starts at rest with the discrete hydrostatic pressure anchored at
// the outlet's pressure (101325 Pa without an outlet) and the void fraction of the initial particles;
// the tracers start from their initial mass fractions with the gas's eps rho as carrier density. After
// averages.start_time every gas step is also a sample of the time averages (diagnostics/time_averages.hpp),
// and every bubbles.interval a bubble frame (diagnostics/bubbles.hpp, bubble_tracker.hpp); whether a step
// ends on a frame time follows from its time alone, so a resumed run takes the same frames. With
// output.particle_forces the DEM records the parts of each particle's force (dem::ForceParts).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "run/coupled_solver.hpp"
#include "casefile/case_config.hpp"
#include "diagnostics/bubble_frame.hpp"
#include "diagnostics/time_averages.hpp"
#include "scalar/tracer_transport.hpp"

namespace freeboard::run {

// What one time-loop step did: the coupled report, the tracer report and a bubble frame when the
// model has them.
struct LoopStepReport {
  std::optional<diagnostics::BubbleFrame> bubbles;
  std::optional<CoupledStepReport> coupled;
  std::optional<scalar::TracerStepReport> tracers;
  double tracer_seconds = 0.0;  // wall time of the tracer step
};

class Simulation {
 public:
  // Builds the model of `config` around `particles` (the initial bed, or a checkpoint's particles that
  // the restore functions and DemSolver::restore then complete).
  Simulation(const casefile::CaseConfig& config, dem::Particles particles);
  ~Simulation();

  LoopStepReport step();

  bool has_gas() const { return m_coupled != nullptr; }
  bool has_tracers() const { return m_tracers != nullptr; }
  // Time averages: cfd-dem cases whose averages.start_time lies before run.end_time.
  bool has_averages() const { return m_averages != nullptr; }
  const diagnostics::TimeAverages& averages() const { return *m_averages; }
  void restore_averages(diagnostics::TimeAverageSums sums) { m_averages->restore(std::move(sums)); }
  // Bubble tracking: cfd-dem cases with bubbles.interval > 0.
  bool has_bubble_tracker() const { return m_bubble_tracker != nullptr; }
  const diagnostics::BubbleTracker& bubble_tracker() const { return *m_bubble_tracker; }
  void restore_bubble_tracks(std::vector<diagnostics::BubbleTrack> tracks) {
    m_bubble_tracker->restore(std::move(tracks));
  }
  dem::DemSolver& dem() { return m_coupled ? m_coupled->dem() : *m_dem_only; }
  const dem::DemSolver& dem() const { return m_coupled ? m_coupled->dem() : *m_dem_only; }
  // The gas solver; only when has_gas().
  const flow::GasSolver& gas() const { return m_coupled->gas(); }
  // The tracers; only when has_tracers().
  const scalar::TracerTransport& tracers() const { return *m_tracers; }
  // Replace the gas or tracer state by a checkpointed one.
  void restore_gas(flow::FlowState state) { m_coupled->gas().state() = std::move(state); }
  void restore_tracers(const scalar::TracerCheckpoint& checkpoint) { m_tracers->restore(checkpoint); }
  // The particle forcing from the current gas state (only when has_gas()): after restore_gas from a
  // checkpoint that kept no forcing.
  void refresh_particle_forcing() { m_coupled->refresh_particle_forcing(); }
  // Simulated time of one time-loop step [s].
  double step_length() const { return m_step_length; }
  double time() const { return dem().time(); }

 private:
  std::unique_ptr<CoupledSolver> m_coupled;
  std::unique_ptr<dem::DemSolver> m_dem_only;
  std::unique_ptr<scalar::TracerTransport> m_tracers;
  std::unique_ptr<diagnostics::TimeAverages> m_averages;
  std::unique_ptr<diagnostics::BubbleTracker> m_bubble_tracker;
  double m_bubble_interval = 0.0, m_bubble_threshold = 0.8;
  std::vector<std::vector<scalar::TracerInjection>> m_injections;  // per tracer
  std::vector<FaceVector> m_inflow_mass_fraction;                  // per tracer, rewritten every step
  double m_step_length = 0.0;
};

// The gas grid of a case: flow.cells over the domain box.
StaggeredGrid gas_grid_from(const casefile::CaseConfig& config);

}  // namespace freeboard::run
