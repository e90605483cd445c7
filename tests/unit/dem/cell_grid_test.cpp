// The cell binning stores only the cells the particles occupy, densely around them or as a sparse list
// of occupied cells, and both forms give the order of a plain lexicographic sort by lattice cell; the
// neighbour list built on a tall, mostly empty box finds exactly the pairs of a brute-force search.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <set>
#include <tuple>
#include <utility>

#include "core/random.hpp"
#include "dem/cell_grid.hpp"
#include "dem/neighbour_list.hpp"
#include "support/dem_builders.hpp"

using namespace freeboard;

namespace {

// The column of the 1 x 17 x 1 m case: about 5.7e9 lattice cells of 1.44 mm.
const Vec3 column{{1.0, 17.0, 1.0}};
const double cell_size = 1.2 * testing::paper_diameter + 0.2 * testing::paper_diameter;

// A dense cloud in a 12 d cube at the bottom, and `n_far` particles high in the column.
std::vector<Vec3> cloud_with_stragglers(int n_cloud, int n_far) {
  SplitMix64 random(17);
  const double box = 12.0 * testing::paper_diameter;
  std::vector<Vec3> centres(std::size_t(n_cloud + n_far));
  for (int i = 0; i < n_cloud; ++i)
    for (int a = 0; a < 3; ++a) centres[i][a] = random.uniform(0.0, box);
  for (int k = 0; k < n_far; ++k) centres[n_cloud + k] = Vec3{{0.3 + 0.1 * k, 5.0 + 3.0 * k, 0.5}};
  return centres;
}

// The reference order: slots sorted by (ix, iy, iz, slot).
std::vector<std::uint32_t> lexicographic_order(const dem::CellGrid& grid, const std::vector<Vec3>& positions) {
  std::vector<std::uint32_t> order(positions.size());
  std::iota(order.begin(), order.end(), std::uint32_t{0});
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return std::tuple(grid.coordinates_of(positions[a]), a) < std::tuple(grid.coordinates_of(positions[b]), b);
  });
  return order;
}

}  // namespace

TEST_CASE("dense and sparse cell bins both give the lexicographic cell order", "[unit][dem][neighbour]") {
  const dem::CellGrid grid(column, cell_size);
  for (const int n_far : {0, 3}) {
    const std::vector<Vec3> positions = cloud_with_stragglers(1500, n_far);
    const dem::CellBins bins = grid.bin(positions);
    INFO(n_far << " particles far above the cloud");
    // Without stragglers the box around the cloud is a few hundred cells; with them, billions.
    CHECK(bins.is_dense() == (n_far == 0));
    CHECK(bins.n_cells_stored() <=
          dem::CellGrid::dense_cells_per_particle * positions.size() + dem::CellGrid::dense_cell_allowance);
    const std::vector<std::uint32_t> expected = lexicographic_order(grid, positions);
    CHECK(std::vector<std::uint32_t>(bins.members().begin(), bins.members().end()) == expected);
    std::size_t listed = 0;
    for (const Vec3& x : positions) {
      const auto members = bins.members_of(grid.coordinates_of(x));
      CHECK(!members.empty());
      listed += members.empty() ? 0 : 1;
    }
    CHECK(listed == positions.size());
    CHECK(bins.members_of({0, grid.n_cells()[1] - 1, 0}).empty());
  }
}

TEST_CASE("the neighbour list on a tall, mostly empty column matches brute force", "[unit][dem][neighbour]") {
  const dem::CellGrid grid(column, cell_size);
  const auto walls = dem::slab_walls(column, true);
  dem::Particles p = testing::paper_particles(cloud_with_stragglers(1500, 3));
  // Two stragglers touching: a pair the sparse cells must find.
  p.position[1501] = p.position[1500] + Vec3{{0.9 * testing::paper_diameter, 0.0, 0.0}};
  dem::NeighbourList list(0.2 * testing::paper_diameter);
  list.build(p, walls, grid, {});
  // Pairs in contact, |x_j - x_i| < 2 R: those the list finds and those of all pairs.
  const double contact = testing::paper_diameter;
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed, brute;
  for (std::size_t i = 0; i < list.n_rows(); ++i)
    for (std::uint32_t e = list.row_begin(i); e < list.row_end(i); ++e) {
      const std::uint32_t j = list.partner(e);
      if (!dem::is_wall_partner(j) && norm(p.position[j] - p.position[i]) < contact)
        listed.emplace(std::uint32_t(i), j);
    }
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j)
      if (norm(p.position[j] - p.position[i]) < contact) brute.emplace(i, j);
  CHECK(listed == brute);
  CHECK(listed.count({1500, 1501}) == 1);
}
