// Plane Couette and Poiseuille flow between two walls, along each pair of axes.
//
// Couette: walls at y = 0 (rest) and y = H (moving at U); the steady profile u = U y / H is linear, so
// the mirror-ghost wall closure and the three-point stencil are exact and the error is round-off.
// Poiseuille: a body force rho g along the channel drives u = rho g y (H - y) / (2 mu); the error comes
// from the wall closure only (O(dy^2)) and the observed order between 8, 16 and 32 cells must be 2.
// Each case is run with the flow along x, y and z in turn (the channel normal the next axis), and the
// errors must agree: the momentum stencil is written once for all axes (STYLE.md principle 3).
#include <array>
#include <cmath>
#include <vector>

#include "support/approx.hpp"
#include "support/flow_builders.hpp"

using namespace freeboard;
using namespace freeboard::flow;
using freeboard::testing::approx;

namespace {

constexpr double channel_height = 0.01;  // H [m]
constexpr double viscosity = 1e-3;       // mu [Pa s]

struct Channel {
  Axis along;
  Axis across;
};

// The three orientations: flow along x, y, z with the walls normal to the next axis.
constexpr std::array<Channel, 3> orientations = {Channel{Axis::x, Axis::y}, Channel{Axis::y, Axis::z},
                                                 Channel{Axis::z, Axis::x}};

Axis third_axis(const Channel& channel) {
  for (Axis axis : all_axes)
    if (axis != channel.along && axis != channel.across) return axis;
  return Axis::x;
}

// Steady channel flow on `n_across` cells; returns the largest error against `exact(y)` [m/s].
template <class Exact>
double channel_error(const Channel& channel, int n_across, double wall_speed, double body_acceleration, Exact&& exact) {
  Index3 cells = {1, 1, 1};
  cells[index(channel.along)] = 4;
  cells[index(channel.across)] = n_across;
  Vec3 size{{channel_height, channel_height, channel_height}};
  const StaggeredGrid grid = StaggeredGrid::box(cells, size);
  BoundarySet boundaries = testing::closed_box();
  testing::make_periodic(boundaries, channel.along);
  testing::make_periodic(boundaries, third_axis(channel));
  boundaries.at(channel.across, Side::high).wall_velocity[index(channel.along)] = wall_speed;
  Vec3 gravity;
  gravity[index(channel.along)] = body_acceleration;

  GasSolver solver(grid, testing::incompressible_gas(viscosity), boundaries, testing::tight_settings(), gravity);
  solver.initialise(testing::uniform_cells(grid, 101325.0), testing::uniform_cells(grid, 1.0));
  const InterphaseMomentum no_exchange(grid);
  // One backward-Euler step of 1e12 s leaves 1/(1 + lambda dt) ~ 1e-14 of the initial transient (viscous
  // decay rate lambda ~ pi^2 mu / (rho H^2) ~ 100/s): the steady state to round-off.
  solver.step(1e12, testing::uniform_cells(grid, 1.0), no_exchange);

  double error = 0.0;
  const FaceField& velocity = solver.state().velocity[channel.along];
  for_each_interior(velocity.layout, [&](const Index3& face) {
    const double y = grid.face_centre(channel.along, face)[index(channel.across)];
    error = std::max(error, std::fabs(velocity(face) - exact(y)));
  });
  return error;
}

}  // namespace

TEST_CASE("Couette flow is linear to round-off along every axis", "[flow][verification]") {
  const double wall_speed = 0.1;
  for (const Channel& channel : orientations) {
    const double error =
        channel_error(channel, 10, wall_speed, 0.0, [&](double y) { return wall_speed * y / channel_height; });
    INFO("flow along " << name(channel.along) << ", walls normal to " << name(channel.across));
    // The discrete solution is exact, so what remains is the outer-iteration tolerance (residuals
    // 1e-12, observed 1.3e-11 of U); a first-order wall closure would leave 1e-2 of U.
    CHECK(error < 1e-10 * wall_speed);
  }
}

TEST_CASE("plane Poiseuille flow converges at second order, equally along every axis", "[flow][verification]") {
  const double acceleration = 1.0;  // rho g / rho [m/s^2]
  const double peak = acceleration * channel_height * channel_height / (8.0 * viscosity);
  auto exact = [&](double y) { return acceleration * y * (channel_height - y) / (2.0 * viscosity); };
  std::array<std::vector<double>, 3> errors;
  for (std::size_t o = 0; o < orientations.size(); ++o)
    for (int n : {8, 16, 32}) errors[o].push_back(channel_error(orientations[o], n, 0.0, acceleration, exact));

  for (std::size_t o = 0; o < orientations.size(); ++o) {
    INFO("flow along " << name(orientations[o].along));
    for (std::size_t level = 1; level < errors[o].size(); ++level) {
      const double order = std::log2(errors[o][level - 1] / errors[o][level]);
      // The wall closure is second order; 1.9..2.1 excludes a first-order or a broken stencil.
      CHECK(order == approx(2.0, 0.1, 0.0));
    }
    // The finest error is a small fraction of the peak velocity (about 0.1 % at 32 cells).
    CHECK(errors[o].back() < 2e-3 * peak);
    // The same problem along another axis gives the same error up to round-off.
    for (std::size_t level = 0; level < errors[o].size(); ++level)
      CHECK(errors[o][level] == approx(errors[0][level], 0.0, 1e-9));
  }
}
