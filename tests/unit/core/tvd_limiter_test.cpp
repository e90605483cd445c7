// The TVD limiters against their defining values (Sweby 1984): psi(1) = 1 (second order on smooth
// profiles), psi(r <= 0) = 0 (upwind at extrema), and inside Sweby's region psi <= min(2r, 2).
#include "core/tvd_limiter.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using freeboard::testing::approx;

TEST_CASE("van Leer and Barton limiters take their defining values", "[core][unit]") {
  for (TvdLimiter limiter : {TvdLimiter::van_leer, TvdLimiter::barton}) {
    CHECK(tvd_psi(limiter, 1.0) == approx(1.0, 1e-15, 0.0));  // exact by construction
    CHECK(tvd_psi(limiter, -0.5) == 0.0);
    CHECK(tvd_psi(limiter, 0.0) == 0.0);
    for (double r : {0.1, 0.3, 0.5, 2.0, 10.0}) {
      CHECK(tvd_psi(limiter, r) <= 2.0 * r + 1e-15);
      CHECK(tvd_psi(limiter, r) <= 2.0);
    }
  }
  // van Leer: psi(r) = 2r / (1 + r) for r > 0; Barton: min(2r, 1).
  CHECK(tvd_psi(TvdLimiter::van_leer, 3.0) == approx(1.5, 1e-15, 0.0));
  CHECK(tvd_psi(TvdLimiter::barton, 0.25) == approx(0.5, 1e-15, 0.0));
  CHECK(tvd_psi(TvdLimiter::barton, 3.0) == approx(1.0, 1e-15, 0.0));
  CHECK(tvd_psi(TvdLimiter::upwind, 1.0) == 0.0);
}

TEST_CASE("the TVD face correction is central on a linear profile and zero at an extremum", "[core][unit]") {
  // Linear profile 1, 2, 3: r = 1, the face value is the central average 2.5, correction +0.5.
  CHECK(tvd_face_correction(TvdLimiter::van_leer, 1.0, 2.0, 3.0) == approx(0.5, 1e-15, 0.0));
  CHECK(tvd_face_correction(TvdLimiter::barton, 1.0, 2.0, 3.0) == approx(0.5, 1e-15, 0.0));
  // A local maximum at the upwind node: no correction, so no new extremum.
  CHECK(tvd_face_correction(TvdLimiter::van_leer, 1.0, 3.0, 2.0) == 0.0);
  // A flat profile: no correction and no division by zero.
  CHECK(tvd_face_correction(TvdLimiter::van_leer, 2.0, 2.0, 2.0) == 0.0);
}
