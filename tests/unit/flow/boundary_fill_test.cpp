// Ghost values and boundary velocities: the wall mirror, zero gradient, outlet pressure, inflow profile.
#include "flow/boundary_fill.hpp"
#include "support/approx.hpp"
#include "support/flow_builders.hpp"

using namespace freeboard;
using namespace freeboard::flow;
using freeboard::testing::approx;

TEST_CASE("a no-slip wall's ghost mirrors the velocity about the wall speed", "[flow][unit]") {
  const StaggeredGrid grid = StaggeredGrid::box({3, 3, 1}, Vec3{{1.0, 1.0, 1.0}});
  BoundarySet boundaries;
  boundaries.at(Axis::y, Side::high).wall_velocity = Vec3{{2.0, 0.0, 0.0}};
  boundaries.at(Axis::y, Side::low).slip = WallSlip::free_slip;
  FaceVector velocity(grid, 0.0);
  for_each_interior(velocity[Axis::x].layout, [&](const Index3& face) { velocity[Axis::x](face) = 0.5; });
  fill_velocity_ghosts(velocity, boundaries);
  // Moving lid: u_ghost = 2 U - u, so the average on the wall is U.
  CHECK(velocity[Axis::x]({1, 3, 0}) == approx(3.5, 1e-15, 0.0));
  // Free slip: zero gradient.
  CHECK(velocity[Axis::x]({1, -1, 0}) == approx(0.5, 1e-15, 0.0));
}

TEST_CASE("outlet ghosts hold the outlet pressure, other ghosts copy", "[flow][unit]") {
  const StaggeredGrid grid = StaggeredGrid::box({2, 2, 1}, Vec3{{1.0, 1.0, 1.0}});
  BoundarySet boundaries;
  boundaries.at(Axis::y, Side::high).kind = BoundaryKind::outlet;
  boundaries.at(Axis::y, Side::high).pressure = 9.0e4;
  CellField pressure(grid, 1.0e5);
  pressure({1, 0, 0}) = 1.1e5;
  fill_cell_ghosts(pressure, boundaries, OutletGhost::outlet_pressure);
  CHECK(pressure({0, 2, 0}) == 9.0e4);
  CHECK(pressure({1, -1, 0}) == 1.1e5);
  CHECK(pressure({2, 0, 0}) == 1.1e5);
}

TEST_CASE("inflow faces carry U_s / eps, started segments override in order and ramp linearly", "[flow][unit]") {
  const StaggeredGrid grid = StaggeredGrid::box({4, 2, 1}, Vec3{{0.4, 0.2, 0.01}});
  BoundarySet boundaries;
  BoundaryCondition& inflow = boundaries.at(Axis::y, Side::low);
  inflow.kind = BoundaryKind::inflow;
  inflow.segments.push_back({Vec3{{0.0, 0.0, 0.0}}, Vec3{{0.4, 0.0, 0.01}}, 0.6, 0.0, 0.0});
  inflow.segments.push_back({Vec3{{0.1, 0.0, 0.0}}, Vec3{{0.2, 0.0, 0.01}}, 4.0, 1.0, 2.0});
  CellField void_fraction(grid, 0.4);
  FaceVector velocity(grid, 0.0);
  apply_boundary_velocities(velocity, void_fraction, grid, boundaries, 2.0);  // half-way up the ramp
  CHECK(velocity[Axis::y]({0, 0, 0}) == approx(0.6 / 0.4, 1e-15, 0.0));
  // Half-way up its ramp the jet blends from the plate's 0.6 towards its 4.0: 2.3.
  CHECK(velocity[Axis::y]({1, 0, 0}) == approx(2.3 / 0.4, 1e-14, 0.0));
  // Before its start the jet's faces blow with the plate.
  CHECK(inflow.inflow_velocity(grid.face_centre(Axis::y, {1, 0, 0}), 1, 0.5) == 0.6);
  CHECK(inflow.inflow_velocity(grid.face_centre(Axis::y, {1, 0, 0}), 1, 5.0) == 4.0);
  // The wall at the top has zero normal velocity.
  CHECK(velocity[Axis::y]({1, 2, 0}) == 0.0);
}
