// TracerSettings: the numerical choices of passive-tracer transport (time integrator, face limiter,
// sub-step limits, implicit-solver tolerances).
//
// The sub-step h of a flow step dt is dt / N with the smallest N for which, in every cell,
//   courant / courant_limit + diffusion_number / diffusion_limit <= 1   (explicit integrators)
//   courant / courant_limit <= 1                                        (imex: diffusion is implicit)
// where courant = h sum_out |F| / (m V) and diffusion_number = h sum_f m_f D A_f / (dx_f m V), with m
// the smaller carrier density of the two time levels (docs/model.md §19). A forward-Euler step of the
// limited scheme keeps 0 <= c <= 1 for (1 + psi_max / 2) courant + diffusion_number <= 1; psi_max = 2 for
// van Leer and Barton, hence the default courant_limit 0.5. The SSP integrators keep that bound per step
// (Shu & Osher 1988), the IMEX tables do not (docs/model.md §19). Does not hold physical
// properties: the diffusivity belongs to each tracer.
#pragma once

#include "core/tvd_limiter.hpp"

namespace freeboard::scalar {

enum class TracerIntegrator {
  ssp_rk3,  // Shu-Osher SSP-RK3, explicit advection and diffusion, bounded
  heun,     // Heun (SSP-RK2, ARKODE_HEUN_EULER_2_1_2's coefficients), explicit, bounded
  imex      // ARK324L2SA: explicit advection, implicit diffusion (SPGMR); bounded only to solver tolerance
};

struct TracerSettings {
  TracerIntegrator integrator = TracerIntegrator::ssp_rk3;
  TvdLimiter limiter = TvdLimiter::van_leer;
  double courant_limit = 0.5;              // largest advective Courant number of a sub-step [-]
  double diffusion_limit = 0.5;            // largest explicit diffusion number of a sub-step [-], half the FE bound
  int max_sub_steps = 100000;              // more sub-steps in one flow step is treated as a solver failure
  double imex_relative_tolerance = 1e-10;  // Newton / Krylov tolerance of the implicit stages [-]
  double imex_absolute_tolerance = 1e-14;  // same, absolute, in tracer density m c [kg/m^3]
  int krylov_max_dimension = 50;           // SPGMR subspace size before a restart
  friend bool operator==(const TracerSettings&, const TracerSettings&) = default;
};

}  // namespace freeboard::scalar
