// TracerStepIntegrator: advances the tracer ODE system of one flow step through SUNDIALS ARKODE 6.x.
//
// ssp_rk3: ERKStep with a custom Butcher table, the Shu-Osher SSP-RK3 (c = [0, 1, 1/2],
//   A = [[0,0,0],[1,0,0],[1/4,1/4,0]], b = [1/6,1/6,2/3]; Shu & Osher 1988, eq. 2.18), which is a convex
//   combination of forward-Euler steps and therefore keeps their bound on c.
// heun: ERKStep with Heun's table (SSP-RK2, the A and b of ARKODE_HEUN_EULER_2_1_2) padded with an unused
//   third stage, because ERKStep 6.4 mistakes Heun for a first-same-as-last method (llnl/sundials#311).
// imex: ARKStep, advection explicit and diffusion implicit with the ARK324L2SA pair (Kennedy & Carpenter
//   2003), Newton with the matrix-free SPGMR solver and the exact Jacobian-vector product (diffusion is
//   affine in q), ARKStepSetLinear(1) because m, hence the Jacobian, changes in time.
// All use a fixed step h and run in ARK_ONE_STEP mode, so that the mass-fraction range is checked after
// every sub-step. Every flow step starts with ERKStepReInit / ARKStepReInit from tau = 0: nothing (step
// history, Newton state) carries over between flow steps, which keeps restarts bitwise reproducible. The
// sub-step count comes from sub_step_plan; the equations from tracer_rates.
#pragma once

#include <exception>
#include <memory>
#include <vector>

#include "scalar/sundials_handles.hpp"
#include "scalar/tracer_rates.hpp"
#include "scalar/tracer_settings.hpp"

namespace freeboard::scalar {

struct IntegratorStatistics {
  long n_sub_steps = 0;
  long n_explicit_rhs_evaluations = 0;
  long n_implicit_rhs_evaluations = 0;
  long n_linear_iterations = 0;
  long n_nonlinear_iterations = 0;
  double smallest_mass_fraction = 0.0;  // over all sub-step ends, tracers and cells
  double largest_mass_fraction = 0.0;
};

class TracerStepIntegrator {
 public:
  TracerStepIntegrator(const TracerSettings& settings, TracerRates& rates);

  // Advances `state` (laid out as rates.layout()) by `n_sub_steps` steps of `sub_step` [s] from tau = 0,
  // with the step inputs already given to the rates. Throws SolverError on any SUNDIALS failure or a
  // non-finite state.
  IntegratorStatistics advance(std::vector<double>& state, int n_sub_steps, double sub_step);

  // The right-hand sides as SUNDIALS calls them; `user_data` is the integrator.
  static int explicit_rhs(sunrealtype tau, N_Vector state, N_Vector rate, void* user_data);
  static int implicit_rhs(sunrealtype tau, N_Vector state, N_Vector rate, void* user_data);
  static int total_rhs(sunrealtype tau, N_Vector state, N_Vector rate, void* user_data);
  static int jacobian_times(N_Vector direction, N_Vector product, sunrealtype tau, N_Vector state, N_Vector rate,
                            void* user_data, N_Vector work);

 private:
  // Runs `evaluate` and turns an exception into SUNDIALS' unrecoverable return code, kept for rethrow.
  template <class Evaluate>
  int guarded(Evaluate&& evaluate);
  void reinitialise(double sub_step);
  void read_counters(long counters[4]) const;

  TracerSettings m_settings;
  TracerRates& m_rates;
  std::exception_ptr m_failure;
  // Declaration order is destruction order reversed: ARKODE memory goes first, the context last.
  SundialsContext m_context;
  SerialVector m_state;
  std::unique_ptr<LinearSolver> m_linear_solver;
  std::unique_ptr<ButcherTable> m_table;
  std::unique_ptr<ArkodeMemory> m_memory;
};

}  // namespace freeboard::scalar
