// The discrete restitution of the two integrators and its inversion for the damping ratio.
#include "dem/damping_calibration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

#include "dem/impact_replica.hpp"

namespace freeboard::dem {

namespace {

using Complex = std::complex<double>;

// Principal root of the Adams-Bashforth 3 characteristic polynomial for μ = λh, by Newton's method
// from exp(μ), which it approximates to O(μ⁴).
Complex adams_bashforth_root(Complex mu) {
  Complex z = std::exp(mu);
  for (int iteration = 0; iteration < 20; ++iteration) {
    const Complex p = z * z * z - z * z - mu * (23.0 * z * z - 16.0 * z + 5.0) / 12.0;
    const Complex dp = 3.0 * z * z - 2.0 * z - mu * (46.0 * z - 16.0) / 12.0;
    const Complex change = p / dp;
    z -= change;
    if (std::abs(change) < 1e-15 * std::abs(z)) break;
  }
  return z;
}

// Eigenvalue with positive imaginary part of the velocity Verlet map of the header paragraph; zero
// when both eigenvalues are real.
Complex velocity_verlet_root(double zeta, double y) {
  const double a = 1.0 - y * y, b = 1.0 - 2.0 * zeta * y, c = -y * y, d = b;
  const double half_trace = 0.5 * (a + d), determinant = a * d - b * c;
  const double discriminant = half_trace * half_trace - determinant;
  if (discriminant >= 0.0) return Complex{};
  return {half_trace, std::sqrt(-discriminant)};
}

// The event stage of event_calibrated_damping_ratio, from the eigenvalue's root `zeta`.
double refined_for_events(double restitution, double scaled_frequency, IntegratorKind integrator, double zeta) {
  if (!(scaled_frequency > 0.0)) return zeta;
  // Newton on the mean rebound of the replica, slope by a forward difference, from the eigenvalue's ζ:
  // the events move e by at most a few 1e-4, so two or three iterations reach round-off.
  for (int iteration = 0; iteration < 8; ++iteration) {
    const double dz = 1e-7;
    const double g = replica_mean_restitution(zeta, scaled_frequency, integrator) - restitution;
    const double slope = (replica_mean_restitution(zeta + dz, scaled_frequency, integrator) - restitution - g) / dz;
    if (!std::isfinite(g) || !(slope < 0.0)) break;
    const double change = g / slope;
    zeta -= change;
    if (std::fabs(change) < 1e-13) break;
  }
  return zeta;
}

}  // namespace

double discrete_restitution(double damping_ratio, double scaled_frequency, IntegratorKind integrator) {
  const double zeta = damping_ratio, y = scaled_frequency;
  const Complex z = integrator == IntegratorKind::adams_bashforth_3
                        ? adams_bashforth_root(y * Complex{-zeta, std::sqrt(1.0 - zeta * zeta)})
                        : velocity_verlet_root(zeta, y);
  const double angle = std::arg(z);
  if (!(angle > 0.0)) return NAN;
  return std::exp(M_PI * std::log(std::abs(z)) / angle);
}

double calibrated_damping_ratio(double restitution, double scaled_frequency, IntegratorKind integrator) {
  const double log_e = std::log(restitution);
  const double continuous = -log_e / std::sqrt(M_PI * M_PI + log_e * log_e);
  if (!(scaled_frequency > 0.0)) return continuous;
  // Newton on g(ζ) = ln e_h(ζ) - ln e, slope by a forward difference; g is nearly linear in ζ. At
  // e = 1 the root is a slightly negative ζ, a dashpot that returns the energy the scheme dissipates.
  double zeta = continuous;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const double g = std::log(discrete_restitution(zeta, scaled_frequency, integrator)) - log_e;
    const double dz = 1e-7;
    const double slope = (std::log(discrete_restitution(zeta + dz, scaled_frequency, integrator)) - log_e - g) / dz;
    if (!std::isfinite(g) || !std::isfinite(slope) || slope == 0.0) return continuous;
    const double change = g / slope;
    zeta -= change;
    if (std::fabs(change) < 1e-14) break;
  }
  return std::fabs(zeta) < 1.0 ? zeta : continuous;
}

double event_calibrated_damping_ratio(double restitution, double scaled_frequency, IntegratorKind integrator) {
  return refined_for_events(restitution, scaled_frequency, integrator,
                            calibrated_damping_ratio(restitution, scaled_frequency, integrator));
}

DampingTable::DampingTable(double restitution, double largest_scaled_frequency, IntegratorKind integrator)
    : m_inverse_spacing(double(n_intervals) / largest_scaled_frequency) {
  // The events' share, event_calibrated - calibrated, is smooth (it grows as y⁴) and costs a replica
  // solve: it is solved on every eighth node and interpolated linearly between them (below 1e-5 of ζ),
  // so that a table takes milliseconds; the eigenvalue's root is solved on every node.
  constexpr int coarse = 8;
  for (int k = 0; k <= n_intervals; ++k)
    m_ratio[k] = calibrated_damping_ratio(restitution, largest_scaled_frequency * k / n_intervals, integrator);
  std::array<double, n_intervals / coarse + 1> event_share{};
  for (int j = 1; j <= n_intervals / coarse; ++j) {
    const double eigenvalue_root = m_ratio[j * coarse];
    event_share[j] = refined_for_events(restitution, largest_scaled_frequency * j * coarse / n_intervals, integrator,
                                        eigenvalue_root) -
                     eigenvalue_root;
  }
  for (int k = 0; k <= n_intervals; ++k) {
    const int j = std::min(k / coarse, n_intervals / coarse - 1);
    const double weight = double(k - j * coarse) / coarse;
    m_ratio[k] += event_share[j] + weight * (event_share[j + 1] - event_share[j]);
  }
}

}  // namespace freeboard::dem
