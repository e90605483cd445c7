// An advected, diffusing Gaussian in a periodic box at two Peclet numbers on three grids: the observed
// order of the error against the analytic solution is about 1 for upwind and at least 1.5 for the TVD
// limiters; the same 1D problem along x, y and z gives the same error (one code path per axis).
#include <cmath>

#include "scalar/tracer_transport.hpp"
#include "support/approx.hpp"
#include "support/scalar_builders.hpp"

using namespace freeboard;
using namespace freeboard::scalar;
using namespace freeboard::testing;

namespace {

constexpr double box_length = 1.0;      // [m]
constexpr double speed = 1.0;           // [m/s]
constexpr double initial_width = 0.05;  // sigma0 [m]
constexpr double start_centre = 0.3;    // [m]
constexpr double duration = 0.5;        // [s]

// c(x, t) = sigma0 / sigma exp(-(x - x0 - u t)^2 / (2 sigma^2)), sigma^2 = sigma0^2 + 2 D t, with the
// periodic images that matter.
double exact(double x, double time, double diffusivity) {
  const double variance = initial_width * initial_width + 2.0 * diffusivity * time;
  double value = 0.0;
  for (int image = -2; image <= 2; ++image) {
    const double distance = x - start_centre - speed * time + image * box_length;
    value += std::exp(-0.5 * distance * distance / variance);
  }
  return initial_width / std::sqrt(variance) * value;
}

// Relative L1 error after `duration` on `n_cells` cells along `axis`.
double gaussian_error(Axis axis, int n_cells, TvdLimiter limiter, double peclet) {
  Index3 cells = {1, 1, 1};
  cells[index(axis)] = n_cells;
  Vec3 size{{0.01, 0.01, 0.01}};
  size[index(axis)] = box_length;
  const StaggeredGrid grid = StaggeredGrid::box(cells, size);
  std::array<bool, 3> periodic = {false, false, false};
  periodic[index(axis)] = true;
  const double diffusivity = speed * box_length / peclet;
  TracerSettings settings;
  settings.limiter = limiter;
  TracerTransport transport(grid, periodic, settings, {"pulse"}, {diffusivity});
  transport.initialise(CellField(grid, 1.2),
                       {cell_field(grid, [&](const Vec3& x) { return exact(x[index(axis)], 0.0, diffusivity); })});
  const FaceVector flux = face_vector(grid, [&](Axis face_axis, const Index3&, const Vec3&) {
    return face_axis == axis ? 1.2 * speed * grid.face_area(axis) : 0.0;
  });
  for (int step = 0; step < 5; ++step)
    transport.step(duration / 5, flux, CellField(grid, 1.2), {FaceVector(grid, 0.0)});
  const CellField& fraction = transport.mass_fraction(0);
  double error = 0.0, norm = 0.0;
  for_each_interior(fraction.layout, [&](const Index3& cell) {
    const double expected = exact(grid.cell_centre(cell)[index(axis)], duration, diffusivity);
    error += std::fabs(fraction(cell) - expected);
    norm += expected;
  });
  return error / norm;
}

}  // namespace

TEST_CASE("scalar: advection-diffusion of a Gaussian converges at the expected order", "[scalar][verification]") {
  for (double peclet : {100.0, 1000.0}) {
    for (TvdLimiter limiter : {TvdLimiter::upwind, TvdLimiter::van_leer, TvdLimiter::barton}) {
      // sigma0 = 5, 10 and 20 cells: upwind's numerical diffusion u dx / 2 must be small against
      // sigma0^2 / t for the error to be in its asymptotic range.
      const double coarse = gaussian_error(Axis::x, 100, limiter, peclet);
      const double medium = gaussian_error(Axis::x, 200, limiter, peclet);
      const double fine = gaussian_error(Axis::x, 400, limiter, peclet);
      const double order = std::log2(medium / fine);
      INFO("Pe " << peclet << ", limiter " << int(limiter) << ": errors " << coarse << " " << medium << " " << fine
                 << ", orders " << std::log2(coarse / medium) << " " << order);
      CHECK(fine < medium);
      CHECK(medium < coarse);
      if (limiter == TvdLimiter::upwind) {
        // First order: numerical diffusion u dx / 2. At Pe 1000 the grids are still pre-asymptotic
        // (numerical diffusion several times D; measured 0.81, 0.93 at Pe 100), hence 0.7..1.2.
        CHECK(order > 0.7);
        CHECK(order < 1.2);
        WARN("upwind Pe " << peclet << ": L1 errors " << coarse << ", " << medium << ", " << fine << ", order "
                          << order);
      } else {
        // Second order where smooth; the limiters clip the peak to first order locally, so >= 1.5 overall.
        CHECK(order >= 1.5);
        WARN("limiter " << int(limiter) << " Pe " << peclet << ": L1 errors " << coarse << ", " << medium << ", "
                        << fine << ", order " << order);
      }
    }
  }
}

TEST_CASE("scalar: the same 1D problem along x, y and z gives the same error", "[scalar][verification]") {
  for (TvdLimiter limiter : {TvdLimiter::upwind, TvdLimiter::van_leer, TvdLimiter::barton}) {
    const double along_x = gaussian_error(Axis::x, 64, limiter, 300.0);
    // Round-off only: the per-cell arithmetic is identical, only the order of the x-fastest loops differs.
    CHECK(gaussian_error(Axis::y, 64, limiter, 300.0) == approx(along_x, 0.0, 1e-12));
    CHECK(gaussian_error(Axis::z, 64, limiter, 300.0) == approx(along_x, 0.0, 1e-12));
  }
}
