#include "scalar/tracer_integrator.hpp"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace freeboard::scalar {

namespace {

TracerStepIntegrator& integrator_of(void* user_data) { return *static_cast<TracerStepIntegrator*>(user_data); }

}  // namespace

TracerStepIntegrator::TracerStepIntegrator(const TracerSettings& settings, TracerRates& rates)
    : m_settings(settings), m_rates(rates), m_state(rates.layout().size(), m_context) {
  N_VConst(0.0, m_state.get());
  if (settings.integrator == TracerIntegrator::imex) {
    m_memory =
        std::make_unique<ArkodeMemory>(ARKStepCreate(explicit_rhs, implicit_rhs, 0.0, m_state.get(), m_context.get()),
                                       ArkodeMemory::Module::ark_step, "ARKStepCreate");
    void* memory = m_memory->get();
    check_sundials(ARKStepSetUserData(memory, this), "ARKStepSetUserData");
    check_sundials(ARKStepSetTableNum(memory, ARKODE_ARK324L2SA_DIRK_4_2_3, ARKODE_ARK324L2SA_ERK_4_2_3),
                   "ARKStepSetTableNum");
    check_sundials(ARKStepSStolerances(memory, settings.imex_relative_tolerance, settings.imex_absolute_tolerance),
                   "ARKStepSStolerances");
    m_linear_solver = std::make_unique<LinearSolver>(SUNLinSol_SPGMR(m_state.get(), SUN_PREC_NONE,
                                                                     settings.krylov_max_dimension, m_context.get()),
                                                     "SUNLinSol_SPGMR");
    check_sundials(ARKStepSetLinearSolver(memory, m_linear_solver->get(), nullptr), "ARKStepSetLinearSolver");
    check_sundials(ARKStepSetJacTimes(memory, nullptr, jacobian_times), "ARKStepSetJacTimes");
    // Diffusion is affine in q (one Newton iteration solves it); its Jacobian changes in time with m.
    check_sundials(ARKStepSetLinear(memory, 1), "ARKStepSetLinear");
    return;
  }
  m_memory = std::make_unique<ArkodeMemory>(ERKStepCreate(total_rhs, 0.0, m_state.get(), m_context.get()),
                                            ArkodeMemory::Module::erk_step, "ERKStepCreate");
  void* memory = m_memory->get();
  check_sundials(ERKStepSetUserData(memory, this), "ERKStepSetUserData");
  if (settings.integrator == TracerIntegrator::heun) {
    // Heun (ARKODE_HEUN_EULER_2_1_2's b and A) padded with a third, unused stage at c = 0: ERKStep 6.4
    // treats any table with c[s-1] = 1 as first-same-as-last and reuses the last stage's f as f(y_n+1)
    // (llnl/sundials issue 311, fixed in 6.6.0), which for Heun gives a wrong, unbounded step.
    sunrealtype nodes[3] = {0.0, 1.0, 0.0};
    sunrealtype coefficients[9] = {0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    sunrealtype weights[3] = {0.5, 0.5, 0.0};
    m_table = std::make_unique<ButcherTable>(ARKodeButcherTable_Create(3, 2, 0, nodes, coefficients, weights, nullptr),
                                             "ARKodeButcherTable_Create");
  } else {
    // Shu-Osher SSP-RK3 in Butcher form, no embedding (fixed steps only).
    sunrealtype nodes[3] = {0.0, 1.0, 0.5};
    sunrealtype coefficients[9] = {0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.25, 0.25, 0.0};
    sunrealtype weights[3] = {1.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0};
    m_table = std::make_unique<ButcherTable>(ARKodeButcherTable_Create(3, 3, 0, nodes, coefficients, weights, nullptr),
                                             "ARKodeButcherTable_Create");
  }
  check_sundials(ERKStepSetTable(memory, m_table->get()), "ERKStepSetTable");
}

template <class Evaluate>
int TracerStepIntegrator::guarded(Evaluate&& evaluate) {
  try {
    evaluate();
    return 0;
  } catch (...) {
    m_failure = std::current_exception();
    return -1;
  }
}

int TracerStepIntegrator::explicit_rhs(sunrealtype tau, N_Vector state, N_Vector rate, void* user_data) {
  TracerStepIntegrator& self = integrator_of(user_data);
  return self.guarded([&] { self.m_rates.advection(tau, N_VGetArrayPointer(state), N_VGetArrayPointer(rate)); });
}

int TracerStepIntegrator::implicit_rhs(sunrealtype tau, N_Vector state, N_Vector rate, void* user_data) {
  TracerStepIntegrator& self = integrator_of(user_data);
  return self.guarded([&] { self.m_rates.diffusion(tau, N_VGetArrayPointer(state), N_VGetArrayPointer(rate)); });
}

int TracerStepIntegrator::total_rhs(sunrealtype tau, N_Vector state, N_Vector rate, void* user_data) {
  TracerStepIntegrator& self = integrator_of(user_data);
  return self.guarded([&] { self.m_rates.total(tau, N_VGetArrayPointer(state), N_VGetArrayPointer(rate)); });
}

int TracerStepIntegrator::jacobian_times(N_Vector direction, N_Vector product, sunrealtype tau, N_Vector, N_Vector,
                                         void* user_data, N_Vector) {
  // The implicit part is affine in q, so J v is the rate of v under its homogeneous part (c_w = 0).
  TracerStepIntegrator& self = integrator_of(user_data);
  return self.guarded([&] {
    self.m_rates.diffusion(tau, N_VGetArrayPointer(direction), N_VGetArrayPointer(product), DiffusionPart::homogeneous);
  });
}

void TracerStepIntegrator::reinitialise(double sub_step) {
  void* memory = m_memory->get();
  if (m_settings.integrator == TracerIntegrator::imex) {
    check_sundials(ARKStepReInit(memory, explicit_rhs, implicit_rhs, 0.0, m_state.get()), "ARKStepReInit");
    check_sundials(ARKStepSetFixedStep(memory, sub_step), "ARKStepSetFixedStep");
  } else {
    check_sundials(ERKStepReInit(memory, total_rhs, 0.0, m_state.get()), "ERKStepReInit");
    check_sundials(ERKStepSetFixedStep(memory, sub_step), "ERKStepSetFixedStep");
  }
}

void TracerStepIntegrator::read_counters(long counters[4]) const {
  void* memory = m_memory->get();
  std::fill(counters, counters + 4, 0L);
  if (m_settings.integrator != TracerIntegrator::imex) {
    check_sundials(ERKStepGetNumRhsEvals(memory, &counters[0]), "ERKStepGetNumRhsEvals");
    return;
  }
  check_sundials(ARKStepGetNumRhsEvals(memory, &counters[0], &counters[1]), "ARKStepGetNumRhsEvals");
  check_sundials(ARKStepGetNumLinIters(memory, &counters[2]), "ARKStepGetNumLinIters");
  check_sundials(ARKStepGetNumNonlinSolvIters(memory, &counters[3]), "ARKStepGetNumNonlinSolvIters");
}

IntegratorStatistics TracerStepIntegrator::advance(std::vector<double>& state, int n_sub_steps, double sub_step) {
  FREEBOARD_CHECK(long(state.size()) == m_rates.layout().size(), SolverError,
                  "tracer integrator: state of " << state.size() << " entries, expected " << m_rates.layout().size());
  std::copy(state.begin(), state.end(), m_state.data());
  reinitialise(sub_step);
  long before[4];
  read_counters(before);

  IntegratorStatistics statistics;
  statistics.smallest_mass_fraction = std::numeric_limits<double>::infinity();
  statistics.largest_mass_fraction = -std::numeric_limits<double>::infinity();
  const bool is_imex = m_settings.integrator == TracerIntegrator::imex;
  const double end = n_sub_steps * sub_step;
  for (int step = 0; step < n_sub_steps; ++step) {
    m_failure = nullptr;
    sunrealtype reached = 0.0;
    const int code = is_imex ? ARKStepEvolve(m_memory->get(), end, m_state.get(), &reached, ARK_ONE_STEP)
                             : ERKStepEvolve(m_memory->get(), end, m_state.get(), &reached, ARK_ONE_STEP);
    if (m_failure) std::rethrow_exception(m_failure);
    check_sundials(code, is_imex ? "ARKStepEvolve" : "ERKStepEvolve");
    const double* values = m_state.data();
    for (long entry = 0; entry < m_rates.layout().size(); ++entry)
      FREEBOARD_CHECK(std::isfinite(values[entry]), SolverError,
                      "tracer integrator: non-finite tracer state at entry " << entry << " after sub-step " << step + 1
                                                                             << " at tau = " << reached << " s");
    m_rates.mass_fraction_range(reached, values, statistics.smallest_mass_fraction, statistics.largest_mass_fraction);
  }

  long after[4];
  read_counters(after);
  statistics.n_sub_steps = n_sub_steps;
  statistics.n_explicit_rhs_evaluations = after[0] - before[0];
  statistics.n_implicit_rhs_evaluations = after[1] - before[1];
  statistics.n_linear_iterations = after[2] - before[2];
  statistics.n_nonlinear_iterations = after[3] - before[3];
  std::copy(m_state.data(), m_state.data() + state.size(), state.begin());
  return statistics;
}

}  // namespace freeboard::scalar
