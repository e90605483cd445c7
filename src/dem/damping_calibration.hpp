// The normal damping of the linear spring-dashpot calibrated to the discrete integrator (docs/model.md §3a).
//
// The continuous damped oscillator m_eff x'' = -k_n x - η_n x' rebounds with e = exp(-π ζ/sqrt(1-ζ²)),
// η_n = 2 ζ sqrt(m_eff k_n). An explicit integrator at a step h with y = ω_0 h = h sqrt(k_n/m_eff)
// turns the oscillator into a linear recurrence whose dominant eigenvalues z, z̄ replace exp(λh),
// λ = ω_0 (-ζ + i sqrt(1-ζ²)); over the contact, which lasts π/arg z steps, the amplitude falls by
//   e_h(ζ, y) = exp(π ln|z| / arg z).
// Adams-Bashforth 3: z is the principal root of z³ - z² - μ (23 z² - 16 z + 5)/12 = 0 with μ = λh; its
// extra dissipation on the oscillator, -(3/8) Re μ⁴ per step, lowers e by about (3π/8) y³ (0.13 % at
// y = 0.103, the reference bed's wall contact at 5 µs; 0.36 % for its pairs, y = 0.146).
// Velocity Verlet (the dashpot reads the half-step velocity): z is an eigenvalue of
//   [[1 - y², 1 - 2ζy], [-y², 1 - 2ζy]]  acting on (x_n, h v_{n-1/2}),
// which keeps e = 1 exactly and lowers e < 1 by O(ζ y²) (0.8 % at e = 0.5, y = 0.103).
// The calibrated damping ratio ζ_h(e, y) solves e_h(ζ_h, y) = e, so the discrete scheme rebounds with
// the set e; it depends on the pair through y, and a table over y (built once per law for the range of
// effective masses of the run) serves every pair.
#pragma once

#include <array>

#include "dem/integrators.hpp"

namespace freeboard::dem {

// e_h(ζ, y) of the header paragraph for the given integrator; |ζ| < 1, y = ω_0 h > 0.
double discrete_restitution(double damping_ratio, double scaled_frequency, IntegratorKind integrator);

// ζ_h with e_h(ζ_h, y) = restitution, by Newton's method from the continuous ζ; restitution in (0, 1].
// Returns the continuous ζ when the scheme has no oscillating eigenvalue pair at this y (far beyond the
// t_c/10 rule).
double calibrated_damping_ratio(double restitution, double scaled_frequency, IntegratorKind integrator);

// ζ_h refined for the contact events: the root of the mean rebound over onset phases of the impact
// replica (impact_replica.hpp), from calibrated_damping_ratio. The eigenvalue sees the steady
// oscillation only; the transients of the scheme at first touch and at separation add a shift that
// grows as y⁴ (+0.034 % of e for a reference pair with AB3) and a part that depends on the onset
// phase, which no ζ can remove. This is the ratio the force loop uses.
double event_calibrated_damping_ratio(double restitution, double scaled_frequency, IntegratorKind integrator);

// ζ_h (event_calibrated_damping_ratio) on a uniform grid of y in [0, largest], read by linear
// interpolation (its error, piecewise smooth data on 256 intervals, is below 1e-5 of ζ at the reference
// bed's step, 1e-6 of e).
class DampingTable {
 public:
  DampingTable() = default;
  DampingTable(double restitution, double largest_scaled_frequency, IntegratorKind integrator);

  // ζ_h at y; y beyond the table's range is clamped to its end.
  double at(double scaled_frequency) const {
    double position = scaled_frequency * m_inverse_spacing;
    if (position >= double(n_intervals)) position = double(n_intervals) - 1e-9;
    const int index = int(position);
    const double weight = position - double(index);
    return m_ratio[index] + weight * (m_ratio[index + 1] - m_ratio[index]);
  }

  friend bool operator==(const DampingTable&, const DampingTable&) = default;

 private:
  static constexpr int n_intervals = 256;
  std::array<double, n_intervals + 1> m_ratio{};
  double m_inverse_spacing = 0.0;
};

}  // namespace freeboard::dem
