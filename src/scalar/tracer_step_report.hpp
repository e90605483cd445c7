// TracerStepReport: what one tracer flow step did, for the caller's log.
//
// The carrier-density drift max_cells |m - eps rho| / (eps rho) at t^(n+1) compares the tracer module's own
// carrier density (advanced with the face fluxes, carrier_density.hpp) with the gas solver's; it should
// be of the order of the gas solver's mass residual. Counters are per flow step.
#pragma once

namespace freeboard::scalar {

struct TracerStepReport {
  int n_sub_steps = 0;
  long n_explicit_rhs_evaluations = 0;    // advection (and, for explicit integrators, diffusion) evaluations
  long n_implicit_rhs_evaluations = 0;    // diffusion evaluations of the IMEX path
  long n_linear_iterations = 0;           // SPGMR iterations (IMEX)
  long n_nonlinear_iterations = 0;        // Newton iterations (IMEX)
  double largest_courant_number = 0.0;    // h sum_out |F| / (m V) of the sub-step [-]
  double largest_diffusion_number = 0.0;  // explicit integrators only [-]
  double carrier_density_drift = 0.0;     // [-]
  double smallest_mass_fraction = 0.0;    // over all sub-steps, tracers and cells [-]
  double largest_mass_fraction = 0.0;
};

}  // namespace freeboard::scalar
