// A Gaussian diffusing in still gas: the variance grows as sigma^2 = sigma0^2 + 2 D t and the peak falls
// as sigma0 / sigma (1D), through the explicit and the IMEX path; on a diffusion-dominated problem the
// two paths agree.
#include <algorithm>
#include <cmath>

#include "scalar/tracer_transport.hpp"
#include "support/approx.hpp"
#include "support/scalar_builders.hpp"

using namespace freeboard;
using namespace freeboard::scalar;
using namespace freeboard::testing;

namespace {

constexpr double acetone_in_air = 1.1e-5;  // [m^2/s]
constexpr double initial_width = 1e-3;     // sigma0 [m]

struct Moments {
  double variance = 0.0;  // [m^2]
  double peak = 0.0;      // [-]
};

Moments moments(const StaggeredGrid& grid, const CellField& fraction) {
  const double mass = sum_cells(grid, [&](const Index3& cell, const Vec3&) { return fraction(cell); });
  const double mean = sum_cells(grid, [&](const Index3& cell, const Vec3& x) { return fraction(cell) * x[0]; }) / mass;
  Moments result;
  result.variance = sum_cells(grid, [&](const Index3& cell,
                                        const Vec3& x) { return fraction(cell) * (x[0] - mean) * (x[0] - mean); }) /
                    mass;
  for_each_interior(fraction.layout, [&](const Index3& cell) { result.peak = std::max(result.peak, fraction(cell)); });
  return result;
}

// Diffuses a Gaussian of width sigma0 centred in a closed 20 mm box (200 cells) for `duration` [s] in
// 10 flow steps; returns the initial and final moments.
std::pair<Moments, Moments> diffuse(TracerIntegrator integrator, double duration) {
  const StaggeredGrid grid = StaggeredGrid::box({200, 1, 1}, Vec3{{0.02, 1e-3, 1e-3}});
  TracerSettings settings;
  settings.integrator = integrator;
  TracerTransport transport(grid, {false, false, false}, settings, {"acetone"}, {acetone_in_air});
  const CellField initial =
      cell_field(grid, [](const Vec3& x) { return std::exp(-0.5 * std::pow((x[0] - 0.01) / initial_width, 2)); });
  transport.initialise(CellField(grid, 1.2), {initial});
  for (int step = 0; step < 10; ++step)
    transport.step(duration / 10, FaceVector(grid, 0.0), CellField(grid, 1.2), {FaceVector(grid, 0.0)});
  return {moments(grid, initial), moments(grid, transport.mass_fraction(0))};
}

}  // namespace

TEST_CASE("scalar: a Gaussian in still gas spreads as sigma^2 = sigma0^2 + 2 D t (explicit and IMEX)",
          "[scalar][verification]") {
  // Until the variance has quadrupled: the width is 2 mm, the walls 5 widths away.
  const double duration = 3.0 * initial_width * initial_width / (2.0 * acetone_in_air);
  for (TracerIntegrator integrator : {TracerIntegrator::ssp_rk3, TracerIntegrator::imex}) {
    INFO("integrator " << int(integrator));
    const auto [start, end] = diffuse(integrator, duration);
    const double growth = 2.0 * acetone_in_air * duration;
    WARN("integrator " << int(integrator) << ": variance growth / 2Dt - 1 = "
                       << (end.variance - start.variance) / growth - 1.0 << ", peak / analytic - 1 = "
                       << end.peak / std::sqrt(start.variance / (start.variance + growth)) - 1.0);
    // 1 %: the discrete Laplacian's second moment is exactly 2 D sum c, so what remains is the walls'
    // truncation of the tails (< 1e-6) and the implicit solver tolerance.
    CHECK(end.variance - start.variance == approx(growth, 0.0, 0.01));
    // 1 %: the peak sigma0 / sigma; cells of sigma0 / 10 and the IMEX path's diffusion number of about 15
    // per step add errors of order 1e-3.
    CHECK(end.peak == approx(std::sqrt(start.variance / (start.variance + growth)), 0.0, 0.01));
  }
}

TEST_CASE("scalar: explicit and IMEX paths agree on a diffusion-dominated problem", "[scalar][verification]") {
  const StaggeredGrid grid = StaggeredGrid::box({24, 24, 1}, Vec3{{0.012, 0.012, 1e-3}});
  const double diffusivity = 1e-4;  // cell Peclet number u dx / D = 0.05
  const auto run = [&](TracerIntegrator integrator) {
    TracerSettings settings;
    settings.integrator = integrator;
    TracerTransport transport(grid, {true, false, false}, settings, {"blob"}, {diffusivity});
    transport.initialise(CellField(grid, 1.2), {cell_field(grid, [](const Vec3& x) {
                           return std::exp(-(std::pow(x[0] - 0.004, 2) + std::pow(x[1] - 0.006, 2)) / 4e-6);
                         })});
    // A slow periodic drift along x: 0.01 m/s.
    const FaceVector flux = face_vector(grid, [&](Axis axis, const Index3&, const Vec3&) {
      return axis == Axis::x ? 1.2 * 0.01 * grid.face_area(Axis::x) : 0.0;
    });
    TracerStepReport report;
    for (int step = 0; step < 20; ++step)
      report = transport.step(5e-3, flux, CellField(grid, 1.2), {FaceVector(grid, 0.0)});
    return std::make_pair(transport.mass_fraction(0), report);
  };
  const auto [explicit_fraction, explicit_report] = run(TracerIntegrator::ssp_rk3);
  const auto [imex_fraction, imex_report] = run(TracerIntegrator::imex);
  // The IMEX path takes one sub-step per flow step against the explicit path's many.
  CHECK(imex_report.n_sub_steps == 1);
  CHECK(explicit_report.n_sub_steps > 10);
  CHECK(imex_report.n_linear_iterations > 0);
  double largest = 0.0, difference = 0.0;
  for_each_interior(explicit_fraction.layout, [&](const Index3& cell) {
    largest = std::max(largest, explicit_fraction(cell));
    difference = std::max(difference, std::fabs(explicit_fraction(cell) - imex_fraction(cell)));
  });
  // 1e-3 of the peak: both are third order in time; the IMEX step (diffusion number about 40) has a
  // time error of order (h D / dx^2)^3 e^(...) on the fastest-decaying modes only, which carry little mass.
  INFO("largest difference " << difference << " of a peak " << largest);
  CHECK(difference < 1e-3 * largest);
}
