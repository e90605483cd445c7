// Which stored entries are unknowns, and periodic images mapping to the same row.
#include "flow/unknown_numbering.hpp"
#include "support/approx.hpp"
#include "support/flow_builders.hpp"

using namespace freeboard;
using namespace freeboard::flow;

TEST_CASE("walls and inflows fix their boundary faces; outlets leave them unknown", "[flow][unit]") {
  const StaggeredGrid grid = StaggeredGrid::box({3, 4, 1}, Vec3{{1.0, 1.0, 1.0}});
  BoundarySet boundaries;
  boundaries.at(Axis::y, Side::low).kind = BoundaryKind::inflow;
  boundaries.at(Axis::y, Side::high).kind = BoundaryKind::outlet;
  const UnknownNumbering cells = UnknownNumbering::for_cells(grid, boundaries);
  CHECK(cells.n_rows() == 12);
  const UnknownNumbering x_faces = UnknownNumbering::for_faces(grid, boundaries, Axis::x);
  CHECK(x_faces.n_rows() == 2 * 4);  // walls at x = 0 and x = 1: only the two inner columns
  const UnknownNumbering y_faces = UnknownNumbering::for_faces(grid, boundaries, Axis::y);
  CHECK(y_faces.n_rows() == 3 * 4);  // inflow face fixed, outlet face unknown
  CHECK(y_faces.row_of({0, 0, 0}) < 0);
  CHECK(y_faces.row_of({0, 4, 0}) >= 0);
  CHECK(UnknownNumbering::for_faces(grid, boundaries, Axis::z).n_rows() == 0);  // one cell between walls
}

TEST_CASE("periodic images and ghosts map to the row of their canonical entry", "[flow][unit]") {
  const StaggeredGrid grid = StaggeredGrid::box({4, 3, 1}, Vec3{{1.0, 1.0, 1.0}});
  BoundarySet boundaries;
  testing::make_periodic(boundaries, Axis::x);
  const UnknownNumbering x_faces = UnknownNumbering::for_faces(grid, boundaries, Axis::x);
  CHECK(x_faces.n_rows() == 4 * 3);  // faces 0..3; face 4 is face 0
  CHECK(x_faces.row_of({4, 1, 0}) == x_faces.row_of({0, 1, 0}));
  CHECK(x_faces.row_of({-1, 1, 0}) == x_faces.row_of({3, 1, 0}));
  CHECK(x_faces.row_of({5, 1, 0}) == x_faces.row_of({1, 1, 0}));
  const UnknownNumbering cells = UnknownNumbering::for_cells(grid, boundaries);
  CHECK(cells.row_of({-1, 0, 0}) == cells.row_of({3, 0, 0}));
  CHECK(cells.row_of({4, 2, 0}) == cells.row_of({0, 2, 0}));
  CHECK(cells.row_of({0, -1, 0}) < 0);  // a wall ghost is no unknown
}
