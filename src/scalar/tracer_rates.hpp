// TracerRates: the semi-discrete tracer equations of one flow step as right-hand sides of an ODE system.
//
// State y, per tracer: q = m c in every interior cell [kg/m^3] (x fastest), then the tracer mass that has
// entered and left through the boundary since the start of the step [kg]. With m(tau) the carrier density
// at tau (carrier_density.hpp) and c = q / m,
//   dq/dt = -(1/V) sum_f F_f c_f  +  (1/V) sum_f m_f D A_f (c_N - c_P) / dx_f
//   d(injected)/dt = sum_in |F| c_b + sum_fixed m_P D A (c_w - c_P) / (dx / 2),
//   d(outflow)/dt = sum_out |F| c_P,
// the second sum over the faces of the tracer's fixed sides (fixed_mass_fraction_side.hpp).
// Integrating the two boundary entries with the same Runge-Kutta weights as q makes the budget close to
// round-off. The advective part (with the budget entries) is `advection`, the diffusive part
// `diffusion`; the explicit integrators use their sum. The fields of the step are held by reference and
// must outlive the calls. No time stepping here (tracer_integrator).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/grid_field.hpp"
#include "core/tvd_limiter.hpp"
#include "scalar/fixed_mass_fraction_side.hpp"
#include "scalar/tracer_diffusion.hpp"
#include "scalar/tracer_topology.hpp"

namespace freeboard::scalar {

// Where each tracer's entries sit in the state vector.
struct TracerStateLayout {
  long n_cells = 0;
  int n_tracers = 0;

  long block() const { return n_cells + 2; }
  long size() const { return block() * n_tracers; }
  long first_cell(int tracer) const { return block() * tracer; }
  long injected_entry(int tracer) const { return block() * tracer + n_cells; }
  long outflow_entry(int tracer) const { return block() * tracer + n_cells + 1; }
};

// The inputs that stay fixed over one flow step.
struct TracerStepInputs {
  const FaceVector* mass_flux = nullptr;                          // F [kg/s]
  const std::vector<FaceVector>* inflow_mass_fraction = nullptr;  // c_b per tracer [-]
  const CellField* start_density = nullptr;                       // m^n [kg/m^3]
  const CellField* density_rate = nullptr;                        // dm/dt [kg/(m^3 s)]
};

class TracerRates {
 public:
  TracerRates(const TracerTopology& topology, TvdLimiter limiter, std::vector<double> diffusivities);

  const TracerStateLayout& layout() const { return m_layout; }
  void set_step(const TracerStepInputs& inputs) { m_inputs = inputs; }
  // The sides on which `tracer` has a fixed mass fraction for diffusion (none by default).
  void set_fixed_sides(int tracer, std::vector<FixedMassFractionSide> sides) {
    m_fixed_sides.at(tracer) = std::move(sides);
  }

  // Advective rate and boundary flows at tau [s] after the start of the step.
  void advection(double tau, const double* state, double* rate);
  // Diffusive rate at tau and the diffusive inflow through fixed sides in the injected entry; zero in the
  // outflow entry. Affine in `state`; DiffusionPart::homogeneous gives its linear part.
  void diffusion(double tau, const double* state, double* rate, DiffusionPart part = DiffusionPart::full);
  // advection + diffusion.
  void total(double tau, const double* state, double* rate);

  // The smallest and largest mass fraction c = q / m(tau) over all tracers and cells.
  void mass_fraction_range(double tau, const double* state, double& smallest, double& largest);

 private:
  // The advective rate and boundary flows when `with_advection`, plus the given part of the diffusive
  // rate when `diffusion` has one.
  void add_rates(double tau, const double* state, double* rate, bool with_advection,
                 std::optional<DiffusionPart> diffusion);
  void load_density(double tau);
  void load_mass_fraction(int tracer, const double* state);
  void store_rate(int tracer, double* rate) const;

  TracerTopology m_topology;
  TvdLimiter m_limiter;
  std::vector<double> m_diffusivities;
  std::vector<std::vector<FixedMassFractionSide>> m_fixed_sides;  // per tracer
  TracerStateLayout m_layout;
  TracerStepInputs m_inputs;
  CellField m_density;        // m(tau)
  CellField m_mass_fraction;  // c of the tracer being evaluated, ghosts filled
  CellField m_rate;
};

}  // namespace freeboard::scalar
