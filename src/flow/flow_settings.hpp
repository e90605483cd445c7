// FlowSettings: the numerical choices of the gas solver (time scheme, pressure-velocity coupling,
// convection scheme, relaxation, tolerances, linear solvers, health limits).
//
// Defaults: SIMPLEC with alpha_u = 0.9, alpha_p = 1 and the pressure matrix factorised once per step,
// the fastest robust setting measured on the reference grid (6 outer iterations per 1e-4 s step against
// 14.5 for SIMPLE with MFiX's 0.5/0.8; docs/performance.md). The mass tolerance is tighter than MFiX's
// because the tracer's boundedness depends on conserved fluxes (docs/model.md §19).
#pragma once

#include "core/tvd_limiter.hpp"

namespace freeboard::flow {

enum class TimeScheme { backward_euler, bdf2 };
enum class PressureCoupling { simple, simplec };
// automatic: BiCGSTAB with a Jacobi preconditioner for the (strongly diagonally dominant) momentum
// equations and a sparse Cholesky factorisation for the pressure correction, the fastest pair on the
// reference grid (docs/performance.md); direct: sparse LU and Cholesky; iterative: BiCGSTAB with
// Jacobi and conjugate gradients with incomplete Cholesky.
enum class LinearSolverKind { automatic, direct, iterative };

struct FlowSettings {
  TimeScheme time_scheme = TimeScheme::backward_euler;
  PressureCoupling coupling = PressureCoupling::simplec;
  TvdLimiter convection = TvdLimiter::van_leer;  // upwind = first order only
  double velocity_relaxation = 0.9;              // alpha_u of the momentum predictor
  double pressure_relaxation = 1.0;              // alpha_p of p = p* + alpha_p p'
  double mass_tolerance = 1e-6;                  // normalised mass residual for convergence
  double momentum_tolerance = 1e-5;              // normalised momentum residual for convergence
  int max_outer_iterations = 200;
  LinearSolverKind linear_solver = LinearSolverKind::automatic;
  double linear_tolerance = 1e-10;  // relative, for the iterative solvers
  double cfl_limit = 1.0;           // a step above this Courant number is an error
  // Factorise the pressure-correction matrix once per step and reuse it in the later outer iterations
  // (their matrices differ only through rho_f d_f; the converged solution does not depend on it).
  bool freeze_pressure_matrix = true;
  friend bool operator==(const FlowSettings&, const FlowSettings&) = default;
};

}  // namespace freeboard::flow
