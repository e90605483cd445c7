// ReleaseProfile: see release_profile.hpp.
#include "diagnostics/release_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace freeboard::diagnostics {

namespace {

double part_of(const ReleaseSegment& segment, ReleasePart part) {
  switch (part) {
    case ReleasePart::before: return segment.before;
    case ReleasePart::after: return segment.after;
    case ReleasePart::both: break;
  }
  return segment.before + segment.after;
}

// The integral of |xi| over [a, b], a <= b: split at 0, where |xi| has its kink.
double integral_of_absolute_xi(double a, double b) {
  auto signed_half_square = [](double x) { return 0.5 * x * std::abs(x); };  // an antiderivative of |x|
  return signed_half_square(b) - signed_half_square(a);
}

double standard_normal_distribution(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

}  // namespace

double released_between(const ReleaseProfile& profile, double low, double high, ReleasePart part) {
  double total = 0.0;
  for (const ReleaseSegment& segment : profile.segments) {
    const double a = std::max(low, segment.xi_low), b = std::min(high, segment.xi_high);
    if (b > a) total += part_of(segment, part) * (b - a);
  }
  return total;
}

double absolute_moment_between(const ReleaseProfile& profile, double low, double high) {
  double total = 0.0;
  for (const ReleaseSegment& segment : profile.segments) {
    const double a = std::max(low, segment.xi_low), b = std::min(high, segment.xi_high);
    if (b > a) total += part_of(segment, ReleasePart::both) * integral_of_absolute_xi(a, b);
  }
  return total;
}

double smoothed_release(const ReleaseProfile& profile, double xi, double sigma) {
  double value = 0.0;
  for (const ReleaseSegment& segment : profile.segments)
    value += part_of(segment, ReleasePart::both) * (standard_normal_distribution((xi - segment.xi_low) / sigma) -
                                                    standard_normal_distribution((xi - segment.xi_high) / sigma));
  return value;
}

}  // namespace freeboard::diagnostics
