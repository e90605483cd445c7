// The kernel weights: they sum to one wherever the particle is (walls fold, periodic sides wrap), they
// vary continuously with the position, the z faces of the one-cell slab get none, and each face node
// collects the volume of its momentum control volume (half a cell at an inflow).
#include <vector>

#include "coupling/kernel_weights.hpp"
#include "support/approx.hpp"

using namespace freeboard;
using namespace freeboard::coupling;
using freeboard::testing::approx;

namespace {

double total(const NodeWeights& weights) {
  double sum = 0.0;
  for (int k = 0; k < weights.n_nodes; ++k) sum += weights.weight[k];
  return sum;
}

flow::BoundarySet bed_boundaries() {
  flow::BoundarySet boundaries;
  boundaries.at(Axis::y, flow::Side::low).kind = flow::BoundaryKind::inflow;
  boundaries.at(Axis::y, flow::Side::high).kind = flow::BoundaryKind::outlet;
  return boundaries;
}

}  // namespace

TEST_CASE("kernel weights sum to one everywhere, walls and corners included", "[coupling][unit]") {
  const StaggeredGrid grid = StaggeredGrid::box({6, 8, 1}, Vec3{{0.06, 0.08, 0.01}});
  const flow::BoundarySet boundaries = bed_boundaries();
  const KernelWeights cells = KernelWeights::for_cells(grid, boundaries);
  const KernelWeights x_faces = KernelWeights::for_faces(grid, boundaries, Axis::x);
  const KernelWeights y_faces = KernelWeights::for_faces(grid, boundaries, Axis::y);
  for (double x : {0.0001, 0.004, 0.0151, 0.03, 0.0599})
    for (double y : {0.0001, 0.0052, 0.04, 0.0799}) {
      const Vec3 at{{x, y, 0.005}};
      INFO("at (" << x << ", " << y << ")");
      CHECK(total(cells.at(at)) == approx(1.0, 1e-15, 0.0));  // a partition of unity, to round-off
      CHECK(total(x_faces.at(at)) == approx(1.0, 1e-15, 0.0));
      CHECK(total(y_faces.at(at)) == approx(1.0, 1e-15, 0.0));
    }
  // The z faces of a one-cell slab between walls are not unknowns: no weights at all.
  CHECK(KernelWeights::for_faces(grid, boundaries, Axis::z).at({{0.03, 0.04, 0.005}}).n_nodes == 0);
  CHECK(KernelWeights::for_faces(grid, boundaries, Axis::z).is_empty());  // so the exchange skips them
  CHECK_FALSE(cells.is_empty());
  CHECK_FALSE(x_faces.is_empty());
  // Inside, a particle spreads over three by three cells.
  CHECK(cells.at({{0.03, 0.04, 0.005}}).n_nodes == 9);
}

TEST_CASE("kernel weights are continuous in the particle position", "[coupling][unit]") {
  const StaggeredGrid grid = StaggeredGrid::box({6, 6, 1}, Vec3{{0.06, 0.06, 0.01}});
  const KernelWeights cells = KernelWeights::for_cells(grid, bed_boundaries());
  // Across the half-way point between two cell centres the nearest node changes; the weights on a fixed
  // cell must not jump. Cell (2, 2) has storage offset at the node list; compare its weight either side.
  auto weight_of = [&](const Vec3& at, long offset) {
    const NodeWeights weights = cells.at(at);
    for (int k = 0; k < weights.n_nodes; ++k)
      if (weights.offset[k] == offset) return weights.weight[k];
    return 0.0;
  };
  const long cell = FieldLayout(grid.n_cells).offset({2, 2, 0});
  const double boundary = 0.03;  // between cell centres 0.025 and 0.035
  for (double step : {1e-6, 1e-9}) {
    const double below = weight_of({{boundary - step, 0.025, 0.005}}, cell);
    const double above = weight_of({{boundary + step, 0.025, 0.005}}, cell);
    // The quadratic spline's slope is at most 1 per spacing: a jump would show as a difference of order 0.1.
    CHECK(std::fabs(below - above) <= 2.0 * step / 0.01);
  }
}

TEST_CASE("a periodic side wraps the kernel instead of folding it", "[coupling][unit]") {
  const StaggeredGrid grid = StaggeredGrid::box({4, 4, 1}, Vec3{{0.04, 0.04, 0.01}});
  flow::BoundarySet boundaries;
  boundaries.at(Axis::x, flow::Side::low).kind = flow::BoundaryKind::periodic;
  boundaries.at(Axis::x, flow::Side::high).kind = flow::BoundaryKind::periodic;
  const KernelWeights cells = KernelWeights::for_cells(grid, boundaries);
  const NodeWeights weights = cells.at({{0.0001, 0.02, 0.005}});
  const FieldLayout layout(grid.n_cells);
  double on_far_column = 0.0;
  for (int k = 0; k < weights.n_nodes; ++k)
    for (int j = 0; j < 4; ++j)
      if (weights.offset[k] == layout.offset({3, j, 0})) on_far_column += weights.weight[k];
  // The particle sits 0.49 spacings left of the centre of column 0 (s = -0.49): the weight of the node
  // to its left, (1/2 - s)^2 / 2 = 0.49005, lands on column 3 across the periodic side.
  CHECK(on_far_column == approx(0.5 * 0.99 * 0.99, 1e-12, 0.0));
}

TEST_CASE("each face node's weight integrates to its control volume, the inflow's half cell included",
          "[coupling][unit]") {
  // A uniform column of particle positions from the inflow face up: the weight each y-face node
  // collects, times the spacing of the samples, is the length of its control volume (half a cell
  // for the inflow face, a whole one above). Folding the inflow face onto the first interior face
  // would give 0 and 1.5 cells.
  const StaggeredGrid grid = StaggeredGrid::box({1, 8, 1}, Vec3{{0.01, 0.08, 0.01}});
  const KernelWeights y_faces = KernelWeights::for_faces(grid, bed_boundaries(), Axis::y);
  const FieldLayout layout(shifted(grid.n_cells, Axis::y, 1));
  std::vector<double> collected(9, 0.0);
  const int samples = 80000;
  const double step = 0.08 / samples;
  for (int k = 0; k < samples; ++k) {
    const NodeWeights weights = y_faces.at({{0.005, (k + 0.5) * step, 0.005}});
    for (int n = 0; n < weights.n_nodes; ++n)
      collected[(weights.offset[n] - layout.offset({0, 0, 0})) / layout.stride(Axis::y)] += weights.weight[n] * step;
  }
  CHECK(collected[0] == approx(0.005, 1e-9, 0.0));  // midpoint sums of a piecewise quadratic: 1e-10 m
  for (int face = 1; face <= 5; ++face) CHECK(collected[face] == approx(0.01, 1e-9, 0.0));
}
