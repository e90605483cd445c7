// CellGrid: the linked-cell binning behind the neighbour search and the locality sort.
//
// The domain box is cut into cells at least `minimum_cell_size` wide (the neighbour cutoff), so that
// every partner of a particle lies in its own or one of the 26 surrounding cells. Cells are numbered
// x-major, (ix * n_y + iy) * n_z + iz: sorting particles by this number keeps x-columns contiguous,
// which the coloured force loop (contact_forces.cpp) relies on. Particles outside the box are binned
// into the nearest boundary cell, so a stray particle never indexes out of range.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace freeboard::dem {

class CellGrid {
 public:
  CellGrid() = default;
  // Cells covering [0, size] with edges no shorter than minimum_cell_size [m].
  CellGrid(const Vec3& size, double minimum_cell_size);

  std::uint32_t cell_of(const Vec3& position) const;
  std::array<int, 3> coordinates_of(const Vec3& position) const;
  std::uint32_t linear_index(const std::array<int, 3>& coordinates) const {
    return std::uint32_t((coordinates[0] * m_n_cells[1] + coordinates[1]) * m_n_cells[2] + coordinates[2]);
  }
  const std::array<int, 3>& n_cells() const { return m_n_cells; }
  std::size_t n_cells_total() const { return std::size_t(m_n_cells[0]) * m_n_cells[1] * m_n_cells[2]; }

  // Counting sort of the positions by cell: fills `cell_start` (n_cells_total + 1 entries) and
  // `cell_members` (slots, grouped by cell, ascending within a cell).
  void bin(std::span<const Vec3> positions, std::vector<std::uint32_t>& cell_start,
           std::vector<std::uint32_t>& cell_members) const;

 private:
  std::array<int, 3> m_n_cells{1, 1, 1};
  Vec3 m_inverse_cell_size;
};

}  // namespace freeboard::dem
