// TracerTransport: any number of named passive scalars carried by the volume-averaged gas, one code path.
//
// Each tracer's mass fraction c [-] obeys
//   d(m c)/dt + div(F c) = div(m D grad c),   m = eps rho [kg/m^3], D its molecular diffusivity [m^2/s]
// (docs/model.md §19), with the face mass fluxes F [kg/s] of the gas continuity equation held over each flow
// step. The module advances its own carrier density m with the same fluxes (m^(n+1) = m^n - dt sum F / V,
// exact discrete continuity), so a uniform tracer stays uniform to round-off and sum m c V changes
// exactly by the boundary flows; it reports how far m has drifted from the gas's eps rho. A flow step is
// split into equal sub-steps under the Courant and diffusion bounds (sub_step_plan) and integrated by
// ARKODE (tracer_integrator). Injection schedules, case-file parsing and output belong to the caller: it
// passes the inflow mass fractions c_b on boundary faces each step.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/grid_field.hpp"
#include "scalar/fixed_mass_fraction_side.hpp"
#include "scalar/tracer_checkpoint.hpp"
#include "scalar/tracer_settings.hpp"
#include "scalar/tracer_step_report.hpp"
#include "scalar/tracer_topology.hpp"

namespace freeboard::scalar {

class TracerRates;
class TracerStepIntegrator;

// Tracer mass bookkeeping [kg]: in_domain = initial + injected - outflow.
struct TracerBudget {
  double in_domain = 0.0;  // sum m c V
  double injected = 0.0;   // cumulative, through inflow faces and (signed) by diffusion through fixed sides
  double outflow = 0.0;    // cumulative, through outflow faces
};

class TracerTransport {
 public:
  // Throws CaseError for negative or non-finite diffusivities, empty or repeated names, or settings out of range.
  TracerTransport(const StaggeredGrid& grid, std::array<bool, 3> periodic, const TracerSettings& settings,
                  std::vector<std::string> names, std::vector<double> diffusivities);
  ~TracerTransport();
  TracerTransport(const TracerTransport&) = delete;
  TracerTransport& operator=(const TracerTransport&) = delete;

  // Sets m = eps rho (cell centres, > 0) and each tracer's c (in [0, 1]); resets the budget, time and
  // step count. Throws CaseError naming the tracer and cell for values out of range.
  void initialise(const CellField& void_density, const std::vector<CellField>& initial_mass_fractions);

  // Gives `tracer` a fixed mass fraction for diffusion on `side` (fixed_mass_fraction_side.hpp),
  // replacing an earlier one on the same side. Configuration, not state: checkpoints do not hold it.
  // Throws CaseError for a periodic axis or a value outside [0, 1].
  void fix_mass_fraction_on_side(int tracer, const FixedMassFractionSide& side);

  // Advances every tracer by `time_step` [s] with the face mass fluxes `mass_flux` [kg/s] (all faces, the
  // boundary ones included), the gas's eps rho at the end of the step `new_void_density` (for the drift
  // report only) and per tracer the inflow mass fractions on boundary faces. Throws SolverError for
  // mismatched sizes, non-finite input, a non-positive carrier density or an integrator failure.
  TracerStepReport step(double time_step, const FaceVector& mass_flux, const CellField& new_void_density,
                        const std::vector<FaceVector>& inflow_mass_fraction);

  int n_tracers() const { return int(m_names.size()); }
  const std::vector<std::string>& names() const { return m_names; }
  // Position of tracer `name`; throws CaseError when there is none.
  int tracer_index(const std::string& name) const;
  const CellField& mass_fraction(int tracer) const { return m_mass_fraction.at(tracer); }
  const CellField& carrier_density() const { return m_carrier_density; }
  TracerBudget budget(int tracer) const;
  double time() const { return m_time; }
  long n_steps() const { return m_n_steps; }

  TracerCheckpoint checkpoint() const;
  // Throws CaseError when the checkpoint does not fit this grid and tracer list.
  void restore(const TracerCheckpoint& checkpoint);

 private:
  void check_step_inputs(double time_step, const FaceVector& mass_flux, const CellField& new_void_density,
                         const std::vector<FaceVector>& inflow_mass_fraction) const;

  TracerTopology m_topology;
  TracerSettings m_settings;
  std::vector<std::string> m_names;
  std::vector<double> m_diffusivities;
  std::vector<std::vector<FixedMassFractionSide>> m_fixed_sides;  // per tracer
  CellField m_carrier_density;
  std::vector<CellField> m_mass_fraction;
  std::vector<double> m_injected;
  std::vector<double> m_outflow;
  double m_time = 0.0;
  long m_n_steps = 0;
  std::unique_ptr<TracerRates> m_rates;
  std::unique_ptr<TracerStepIntegrator> m_integrator;
};

}  // namespace freeboard::scalar
