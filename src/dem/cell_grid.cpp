// CellGrid: cell geometry and the counting sort of particles into cells.
#include "dem/cell_grid.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace freeboard::dem {

CellGrid::CellGrid(const Vec3& size, double minimum_cell_size) {
  FREEBOARD_CHECK(minimum_cell_size > 0.0, SolverError, "cell grid: cell size " << minimum_cell_size << " m");
  for (int a = 0; a < 3; ++a) {
    m_n_cells[a] = std::max(1, int(std::floor(size[a] / minimum_cell_size)));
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

std::uint32_t CellGrid::cell_of(const Vec3& position) const { return linear_index(coordinates_of(position)); }

void CellGrid::bin(std::span<const Vec3> positions, std::vector<std::uint32_t>& cell_start,
                   std::vector<std::uint32_t>& cell_members) const {
  const std::size_t n = positions.size();
  std::vector<std::uint32_t> cell(n);
  cell_start.assign(n_cells_total() + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = cell_of(positions[i]);
    ++cell_start[cell[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells_total(); ++c) cell_start[c + 1] += cell_start[c];
  cell_members.resize(n);
  std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) cell_members[fill[cell[i]]++] = std::uint32_t(i);
}

}  // namespace freeboard::dem
