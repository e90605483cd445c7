// Particle-particle contact times used by the time-step rule, against hand-computed references.
#include <catch2/catch.hpp>

#include "casefile/contact_time.hpp"
#include "support/approx.hpp"

using freeboard::casefile::particle_contact_times;
using freeboard::testing::approx;

TEST_CASE("contact times of the reference glass beads", "[unit][casefile]") {
  // k_n = 1000 N/m, k_t = 500 N/m, e = 0.94, d = 1.2 mm, rho = 2600 kg/m^3: m_eff = 1.1762e-6 kg,
  // zeta = 0.019692, t_n = pi / (sqrt(k_n / m_eff) sqrt(1 - zeta^2)) = 1.0776e-4 s (the reference value),
  // t_t = pi sqrt((2/7) m_eff / k_t) = 8.1447e-5 s.
  freeboard::dem::ContactParameters contact;
  contact.normal_stiffness = 1000.0;
  contact.tangential_stiffness = 500.0;
  contact.restitution = 0.94;
  const auto times = particle_contact_times(contact, 1.2e-3, 2600.0);
  CHECK(times.normal_duration == approx(1.0776e-4, 0.0, 1e-4));    // reference given to 5 digits
  CHECK(times.tangential_period == approx(8.1447e-5, 0.0, 1e-4));  // hand value to 5 digits
  CHECK(times.limiting == times.tangential_period);
}

TEST_CASE("an elastic contact lasts half the undamped period", "[unit][casefile]") {
  // e = 1: zeta = 0, so t_n = pi sqrt(m_eff / k_n) exactly; k_n = m_eff gives pi.
  const double mass = 2600.0 * 3.141592653589793 * 1e-9 / 6.0;  // d = 1 mm
  freeboard::dem::ContactParameters contact;
  contact.normal_stiffness = mass / 2.0;
  contact.tangential_stiffness = 0.0;
  contact.restitution = 1.0;
  const auto times = particle_contact_times(contact, 1e-3, 2600.0);
  CHECK(times.normal_duration == approx(3.141592653589793, 0.0, 1e-14));  // round-off of a few operations
  CHECK(times.limiting == times.normal_duration);                         // k_t = 0: no tangential limit
}
