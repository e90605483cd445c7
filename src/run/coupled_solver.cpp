#include "run/coupled_solver.hpp"

#include <chrono>

#include "core/error.hpp"
#include "core/wall_clock.hpp"

namespace freeboard::run {

CoupledSolver::CoupledSolver(const dem::DemSettings& dem_settings, dem::Particles particles, const StaggeredGrid& grid,
                             const flow::GasProperties& gas, const flow::BoundarySet& boundaries,
                             const flow::FlowSettings& flow_settings,
                             const coupling::CouplingSettings& coupling_settings, int dem_steps_per_flow_step)
    : m_dem(dem_settings, std::move(particles)),
      m_gas(grid, gas, boundaries, flow_settings, dem_settings.gravity),
      m_exchange(grid, boundaries, coupling_settings, dem_settings.gravity),
      m_dem_steps_per_flow_step(dem_steps_per_flow_step),
      m_void_fraction(grid, 1.0),
      m_interphase(grid) {
  FREEBOARD_CHECK(dem_steps_per_flow_step >= 1, CaseError,
                  "coupling: DEM steps per flow step = " << dem_steps_per_flow_step << ": must be at least 1");
}

void CoupledSolver::initialise(const CellField& pressure, const Vec3& velocity) {
  if (is_two_way()) m_exchange.deposit_void_fraction(m_dem.particles(), m_void_fraction);
  m_gas.initialise(pressure, m_void_fraction, m_dem.time(), velocity);
  m_exchange.gas_to_particles(m_gas.state(), m_gas.gas(), m_dem.particles());
}

void CoupledSolver::refresh_particle_forcing() {
  m_exchange.gas_to_particles(m_gas.state(), m_gas.gas(), m_dem.particles());
}

CoupledStepReport CoupledSolver::step() {
  CoupledStepReport report;
  // 1. The DEM sub-steps under the forcing of the gas at t^n.
  auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < m_dem_steps_per_flow_step; ++k) m_dem.step();
  report.dem_seconds = seconds_since(start);

  // 2. Particles to gas: void fraction and drag at the new positions, with the drag coefficients of
  //    step 1 and the new particle velocities. One-way: the gas keeps eps = 1 and a zero reaction.
  start = std::chrono::steady_clock::now();
  if (is_two_way()) {
    m_exchange.deposit_void_fraction(m_dem.particles(), m_void_fraction);
    m_exchange.particles_to_gas(m_dem.particles(), m_interphase);
  }
  report.coupling_seconds = seconds_since(start);

  // 3. The gas step to t^(n+1).
  start = std::chrono::steady_clock::now();
  report.flow = m_gas.step(flow_time_step(), m_void_fraction, m_interphase);
  report.gas_seconds = seconds_since(start);

  // 4. Gas to particles: the forcing of the next step.
  start = std::chrono::steady_clock::now();
  m_exchange.gas_to_particles(m_gas.state(), m_gas.gas(), m_dem.particles());
  report.coupling_seconds += seconds_since(start);
  return report;
}

}  // namespace freeboard::run
