// CoupledSolver: one flow step of the CFD-DEM model, composed of the DEM solver, the gas solver and
// the interphase exchange (reference paper eq. 1-6; docs/model.md §18 for the sub-stepping).
//
// One coupled step from t^n to t^(n+1) = t^n + K dt_DEM:
//   1. K DEM steps with the gas forcing K_i (u_i - v_i) - V_p grad p set from the gas at t^n (the drag
//      coefficient and the gas values are held, the particle velocity is the current one);
//   2. particles to gas: eps^(n+1) from the new positions; the drag coefficients K_i of step 1 and the
//      new velocities deposited at the new positions as beta and beta v_p on the faces (K_i is one flow
//      step old there: the particles moved a fraction of a cell, and recomputing it would cost a
//      third more coupling time, bench coupled); skipped with one-way coupling, where the gas keeps
//      eps = 1 and no drag reaction;
//   3. gas step to t^(n+1) with eps^(n+1) and the implicit drag;
//   4. gas to particles: the forcing for the next step from the gas at t^(n+1).
// The particles are explicit in the gas state, the gas implicit in its own drag term, as in MFiX and
// CFDEM. This file composes; the physics lives in src/dem, src/flow and src/coupling.
#pragma once

#include <cstdint>

#include "coupling/interphase_exchange.hpp"
#include "dem/dem_solver.hpp"
#include "flow/gas_solver.hpp"

namespace freeboard::run {

struct CoupledStepReport {
  flow::FlowStepReport flow;
  double dem_seconds = 0.0;       // wall time of the K DEM steps
  double coupling_seconds = 0.0;  // wall time of both exchange stages
  double gas_seconds = 0.0;       // wall time of the gas step
};

class CoupledSolver {
 public:
  CoupledSolver(const dem::DemSettings& dem_settings, dem::Particles particles, const StaggeredGrid& grid,
                const flow::GasProperties& gas, const flow::BoundarySet& boundaries,
                const flow::FlowSettings& flow_settings, const coupling::CouplingSettings& coupling_settings,
                int dem_steps_per_flow_step);

  // Starts the gas from `pressure` (interior cells) and the uniform velocity `velocity` [m/s] with
  // the particles' void fraction (1 with one-way coupling), and sets the particle forcing from it.
  void initialise(const CellField& pressure, const Vec3& velocity = {});

  CoupledStepReport step();

  // True when the particles act back on the gas (coupling.mode = "two-way").
  bool is_two_way() const { return m_exchange.settings().mode == coupling::CouplingMode::two_way; }

  // Sets the particle forcing from the current gas state, as step 4 does: for a resume whose
  // checkpoint did not keep the forcing (io/compact_checkpoint.hpp).
  void refresh_particle_forcing();

  dem::DemSolver& dem() { return m_dem; }
  const dem::DemSolver& dem() const { return m_dem; }
  flow::GasSolver& gas() { return m_gas; }
  const flow::GasSolver& gas() const { return m_gas; }
  const coupling::InterphaseExchange& exchange() const { return m_exchange; }
  int dem_steps_per_flow_step() const { return m_dem_steps_per_flow_step; }
  double flow_time_step() const { return m_dem_steps_per_flow_step * m_dem.settings().time_step; }

 private:
  dem::DemSolver m_dem;
  flow::GasSolver m_gas;
  coupling::InterphaseExchange m_exchange;
  int m_dem_steps_per_flow_step;
  CellField m_void_fraction;
  flow::InterphaseMomentum m_interphase;
};

}  // namespace freeboard::run
