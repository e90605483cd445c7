// One normal impact of the linear spring-dashpot through the discrete scheme, in one dimension, for
// the damping calibration of damping_calibration.hpp.
//
// Units m_eff = k_n = 1 and an approach speed of 1, so that the step is y = ω_0 h and the overlap δ
// obeys δ'' = -δ - 2ζ δ' in contact. The replica does what the particle engine does to one head-on
// pair: the integrator of integrators.cpp (Adams-Bashforth 3 continuing a flight's history, or
// velocity Verlet with the forces of the new positions and the half-step velocity) and the force
// loop's corrections at the two contact events (contact_forces.cpp: (θ - 1/2) times the dashpot's
// jump, and the ramp term (h/2) B2(θ) s of the force's rate s = v_n (k_n - η_n²/m_eff)). It sees
// what the eigenvalue analysis of the steady oscillation cannot: the scheme's transients at the
// events, which shift the rebound by up to 0.04 % at the reference bed's pair step (y = 0.146).
#pragma once

#include "dem/integrators.hpp"

namespace freeboard::dem {

// The rebound speed over the approach speed of one impact whose first touch lies `onset_phase` (in
// [0, 1)) of a step before the first force evaluation in contact.
double replica_restitution(double damping_ratio, double scaled_step, IntegratorKind integrator, double onset_phase);

// The mean of replica_restitution over `n_phases` onset phases spread evenly over one step.
double replica_mean_restitution(double damping_ratio, double scaled_step, IntegratorKind integrator, int n_phases = 32);

}  // namespace freeboard::dem
