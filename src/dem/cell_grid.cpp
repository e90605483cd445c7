// CellGrid: cell geometry and the binning of particles into the occupied cells.
#include "dem/cell_grid.hpp"

#include <cmath>
#include <numeric>

#include "core/error.hpp"

namespace freeboard::dem {

CellGrid::CellGrid(const Vec3& size, double minimum_cell_size) {
  FREEBOARD_CHECK(minimum_cell_size > 0.0, SolverError, "cell grid: cell size " << minimum_cell_size << " m");
  for (int a = 0; a < 3; ++a) {
    const double fitting = std::floor(size[a] / minimum_cell_size);
    m_n_cells[a] = int(std::clamp(fitting, 1.0, double(max_cells_per_axis)));
    m_inverse_cell_size[a] = m_n_cells[a] / size[a];
  }
}

std::array<int, 3> CellGrid::coordinates_of(const Vec3& position) const {
  std::array<int, 3> coordinates;
  for (int a = 0; a < 3; ++a) {
    const int cell = int(std::floor(position[a] * m_inverse_cell_size[a]));
    coordinates[a] = std::clamp(cell, 0, m_n_cells[a] - 1);
  }
  return coordinates;
}

CellBins CellGrid::bin(std::span<const Vec3> positions) const {
  std::vector<std::array<int, 3>> cells(positions.size());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < positions.size(); ++i) cells[i] = coordinates_of(positions[i]);
  return bin(cells);
}

CellBins CellGrid::bin(std::span<const std::array<int, 3>> cells) const {
  CellBins bins;
  bins.m_lattice = m_n_cells;
  int lower_x = m_n_cells[0], lower_y = m_n_cells[1], lower_z = m_n_cells[2];
  int upper_x = -1, upper_y = -1, upper_z = -1;
#pragma omp parallel for schedule(static) reduction(min                          \
                                                    : lower_x, lower_y, lower_z) \
    reduction(max                                                                \
              : upper_x, upper_y, upper_z)
  for (std::size_t i = 0; i < cells.size(); ++i) {
    lower_x = std::min(lower_x, cells[i][0]);
    lower_y = std::min(lower_y, cells[i][1]);
    lower_z = std::min(lower_z, cells[i][2]);
    upper_x = std::max(upper_x, cells[i][0]);
    upper_y = std::max(upper_y, cells[i][1]);
    upper_z = std::max(upper_z, cells[i][2]);
  }
  const std::array<int, 3> lower{lower_x, lower_y, lower_z}, upper{upper_x, upper_y, upper_z};
  double box_cells = 1.0;
  for (int a = 0; a < 3; ++a) {
    bins.m_lower[a] = cells.empty() ? 0 : lower[a];
    bins.m_extent[a] = cells.empty() ? 1 : upper[a] - lower[a] + 1;
    box_cells *= bins.m_extent[a];
  }
  const double dense_limit = double(dense_cells_per_particle * cells.size() + dense_cell_allowance);
  bins.m_is_dense = box_cells <= dense_limit;
  if (bins.m_is_dense) bin_dense(cells, bins);
  else bin_sparse(cells, bins);
  return bins;
}

// A counting sort over the box around the occupied cells.
void CellGrid::bin_dense(std::span<const std::array<int, 3>> cells, CellBins& bins) const {
  const std::size_t n = cells.size();
  const std::size_t n_stored = std::size_t(bins.m_extent[0]) * bins.m_extent[1] * bins.m_extent[2];
  std::vector<std::uint32_t> local(n);
  std::vector<std::uint32_t>& cell_start = bins.m_cell_start;
  cell_start.assign(n_stored + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t index = 0;
    for (int a = 0; a < 3; ++a)
      index = index * std::size_t(bins.m_extent[a]) + std::size_t(cells[i][a] - bins.m_lower[a]);
    local[i] = std::uint32_t(index);
    ++cell_start[index + 1];
  }
  for (std::size_t c = 0; c < n_stored; ++c) cell_start[c + 1] += cell_start[c];
  bins.m_members.resize(n);
  std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) bins.m_members[fill[local[i]]++] = std::uint32_t(i);
}

// Slots sorted by (lattice key, slot): the order of the counting sort, without a cell per box cell.
void CellGrid::bin_sparse(std::span<const std::array<int, 3>> cells, CellBins& bins) const {
  const std::size_t n = cells.size();
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) key[i] = bins.lattice_key(cells[i]);
  std::vector<std::uint32_t>& members = bins.m_members;
  members.resize(n);
  std::iota(members.begin(), members.end(), std::uint32_t{0});
  std::sort(members.begin(), members.end(),
            [&](std::uint32_t a, std::uint32_t b) { return key[a] != key[b] ? key[a] < key[b] : a < b; });
  bins.m_keys.clear();
  bins.m_cell_start.clear();
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t cell_key = key[members[k]];
    if (k == 0 || cell_key != bins.m_keys.back()) {
      bins.m_keys.push_back(cell_key);
      bins.m_cell_start.push_back(std::uint32_t(k));
    }
  }
  bins.m_cell_start.push_back(std::uint32_t(n));
}

}  // namespace freeboard::dem
