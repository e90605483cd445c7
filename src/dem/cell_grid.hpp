// CellGrid: the linked-cell binning behind the neighbour search and the locality sort.
//
// The domain box is cut into a lattice of cells at least `minimum_cell_size` wide (the neighbour
// cutoff), so that every partner of a particle lies in its own or one of the 26 surrounding cells.
// Cells are ordered x-major, by (ix, iy, iz) lexicographically: sorting particles by cell keeps
// x-columns contiguous, which the coloured force loop (contact_forces.cpp) relies on. Particles outside
// the box are binned into the nearest boundary cell, so a stray particle never indexes out of range.
//
// The lattice itself holds no memory: only the cells the particles occupy are stored (CellBins). Where
// the box around the occupied cells holds few cells per particle, they are stored densely over that box;
// otherwise (a few particles in a tall column, or particles thrown far above the bed) only the occupied
// cells are kept, as a sorted list of their lattice keys. Both forms group the particles in the same
// order, ascending by cell and by slot within a cell, so which one a binning takes changes no result;
// their memory is bounded by the particle count, not by the box.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace freeboard::dem {

// The particles of one binning, grouped by cell (see CellGrid::bin).
class CellBins {
 public:
  // Every slot, grouped by cell in lattice order, ascending within a cell.
  std::span<const std::uint32_t> members() const { return m_members; }
  // The slots in the cell at lattice coordinates `cell`; empty for a cell that holds none.
  std::span<const std::uint32_t> members_of(const std::array<int, 3>& cell) const {
    if (m_is_dense) {
      std::size_t local = 0;
      for (int a = 0; a < 3; ++a) {
        const int offset = cell[a] - m_lower[a];
        if (offset < 0 || offset >= m_extent[a]) return {};
        local = local * std::size_t(m_extent[a]) + std::size_t(offset);
      }
      return slots(m_cell_start[local], m_cell_start[local + 1]);
    }
    const std::uint64_t key = lattice_key(cell);
    const auto found = std::lower_bound(m_keys.begin(), m_keys.end(), key);
    if (found == m_keys.end() || *found != key) return {};
    const std::size_t k = std::size_t(found - m_keys.begin());
    return slots(m_cell_start[k], m_cell_start[k + 1]);
  }
  // True when the cells are stored over the box around the occupied ones, false for the sparse list.
  bool is_dense() const { return m_is_dense; }
  // Cells stored: those of the box around the occupied ones (dense) or the occupied ones (sparse).
  std::size_t n_cells_stored() const { return m_cell_start.empty() ? 0 : m_cell_start.size() - 1; }

 private:
  friend class CellGrid;
  std::uint64_t lattice_key(const std::array<int, 3>& cell) const {
    return (std::uint64_t(cell[0]) * std::uint64_t(m_lattice[1]) + std::uint64_t(cell[1])) *
               std::uint64_t(m_lattice[2]) +
           std::uint64_t(cell[2]);
  }
  std::span<const std::uint32_t> slots(std::uint32_t begin, std::uint32_t end) const {
    return {m_members.data() + begin, m_members.data() + end};
  }

  bool m_is_dense = true;
  std::array<int, 3> m_lattice{1, 1, 1};  // cells of the whole box along each axis
  std::array<int, 3> m_lower{0, 0, 0};    // dense: first occupied cell along each axis
  std::array<int, 3> m_extent{1, 1, 1};   // dense: cells of the stored box along each axis
  std::vector<std::uint64_t> m_keys;      // sparse: lattice keys of the occupied cells, ascending
  std::vector<std::uint32_t> m_cell_start;
  std::vector<std::uint32_t> m_members;
};

class CellGrid {
 public:
  // Most cells along one axis: keeps lattice keys inside 64 bits; cells are then wider than asked.
  static constexpr int max_cells_per_axis = 1 << 20;

  CellGrid() = default;
  // Cells covering [0, size] with edges no shorter than minimum_cell_size [m].
  CellGrid(const Vec3& size, double minimum_cell_size);

  std::array<int, 3> coordinates_of(const Vec3& position) const;
  const std::array<int, 3>& n_cells() const { return m_n_cells; }

  // Bins the positions by cell: the dense form when the box around the occupied cells holds at most
  // dense_cells_per_particle cells per position (plus a fixed allowance), else the sparse one.
  CellBins bin(std::span<const Vec3> positions) const;
  // The same from the lattice coordinates of the positions (coordinates_of of each).
  CellBins bin(std::span<const std::array<int, 3>> cells) const;
  static constexpr std::size_t dense_cells_per_particle = 8;
  static constexpr std::size_t dense_cell_allowance = 1 << 16;

 private:
  void bin_dense(std::span<const std::array<int, 3>> cells, CellBins& bins) const;
  void bin_sparse(std::span<const std::array<int, 3>> cells, CellBins& bins) const;

  std::array<int, 3> m_n_cells{1, 1, 1};
  Vec3 m_inverse_cell_size;
};

}  // namespace freeboard::dem
