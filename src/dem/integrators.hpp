// Time integration of the particle equations of motion (reference paper eq. 1-2; docs/model.md §6).
//
// Adams-Bashforth 3 (the reference paper's scheme), applied consistently to x (rate v), v (rate a) and
// ω (rate α), for a constant step h:
//   y^{n+1} = y^n + h (23 f^n - 16 f^{n-1} + 5 f^{n-2}) / 12.
// Start-up: the first two steps are taken with Heun's method (explicit trapezoid, SSP-RK2), whose
// O(h^3) local error, made only twice, keeps the global error third order; a forward-Euler or AB2
// starter would make it second order. Each starter step needs a second force evaluation at the
// predicted state (heun_predict, then forces, then heun_correct). Velocity Verlet (kick-drift-kick; forces of the new positions use the half-step
// velocities) is the second-order alternative of the LAMMPS family.
// Accelerations are a = F/m + g and α = T/I with I = (2/5) m R² for solid spheres.
#pragma once

#include "core/vec3.hpp"
#include "dem/particles.hpp"

namespace freeboard::dem {

enum class IntegratorKind { adams_bashforth_3, velocity_verlet };

// Advances positions, velocities and angular velocities from the forces of the current state
// (Adams-Bashforth 3 with the starter above) and shifts the histories.
void advance_adams_bashforth(Particles& particles, const Vec3& gravity, double time_step);

// Heun step, part 1, with the forces of the current state: records them as the newest history level
// (as an Adams-Bashforth step would) and moves to the predicted state y* = y^n + h f(y^n).
void heun_predict(Particles& particles, const Vec3& gravity, double time_step);

// Heun step, part 2, with the forces of the predicted state: y^{n+1} = y^n + (h/2) (f(y^n) + f(y*)).
// y^n is recovered from y* and the recorded f(y^n) (v^n exactly, x^n and ω^n to rounding), so the
// starter needs no copy of the state.
void heun_correct(Particles& particles, const Vec3& gravity, double time_step);

// Velocity Verlet, first half: v += (h/2) a(F), ω += (h/2) α(T), x += h v. Forces of the current state.
void velocity_verlet_kick_drift(Particles& particles, const Vec3& gravity, double time_step);

// Velocity Verlet, second half with the forces at the new positions: v += (h/2) a, ω += (h/2) α.
void velocity_verlet_kick(Particles& particles, const Vec3& gravity, double time_step);

}  // namespace freeboard::dem
