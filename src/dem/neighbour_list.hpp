// NeighbourList: a half Verlet list with a skin, built from linked cells, that owns the contact history.
//
// Row i (a slot) lists every partner j > i with |x_j - x_i| < R_i + R_j + skin, ascending, followed by
// the walls closer than R_i + skin (encoded with wall_partner()). Each entry carries the tangential
// spring ξ of that pair (docs/model.md §4), stored once per pair. The list stays valid until some
// particle has moved more than skin/2 since the build (then two particles may have closed the skin
// between them), which `needs_rebuild` tests.
//
// Each entry also remembers whether the pair was in contact at the last force evaluation, so that the
// force loop can tell a contact that begins or ends (see contact_forces.hpp). Within a row the entries
// in contact come first, each part in ascending partner order (`order_row` restores this after flags
// change): the force loop then runs over the contacts and over the near misses as two loops without
// an unpredictable touching-or-not branch, and the order is a function of the build and the flags
// alone, so a list restored from a checkpoint visits the entries exactly as the running one did. Contact history survives
// rebuilds and re-sorts through ContactRecords keyed by stable ids: before a rebuild the entries in
// contact are exported with their springs, after it they are looked up by id.
//
// For the coloured parallel force loop the slots are cut into a fixed number of equal blocks that does
// not depend on the thread count; `blocks_are_independent` says whether every partner of block b lies
// in block b or b + 1, in which case blocks of one colour (even or odd) can run concurrently.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "dem/cell_grid.hpp"
#include "dem/contact_record.hpp"
#include "dem/particles.hpp"
#include "dem/walls.hpp"

namespace freeboard::dem {

class NeighbourList {
 public:
  // Number of slot blocks of the coloured force loop; fixed so that results do not depend on threads.
  static constexpr int n_blocks = 64;

  explicit NeighbourList(double skin = 0.0) : m_skin(skin) {}

  // Rebuilds the rows for the current positions and restores the given springs (ids, any order).
  void build(const Particles& particles, std::span<const Wall> walls, const CellGrid& grid,
             std::span<const ContactRecord> history);

  // Rebuilds the rows from checkpointed reference positions (x, y, z per slot, as reference_position()
  // returned them), reproducing the rows of the original build exactly.
  void restore(const Particles& particles, std::span<const Wall> walls, const CellGrid& grid,
               std::span<const ContactRecord> history, std::span<const float> reference_position);
  std::span<const float> reference_position() const { return m_reference_position; }

  // True when some particle has moved more than skin/2 since the last build (or none was built).
  bool needs_rebuild(const Particles& particles) const;

  // The entries in contact with their springs, keyed by id, in slot order of the first particle.
  std::vector<ContactRecord> export_history(const Particles& particles) const;

  double skin() const { return m_skin; }
  // The largest particle radius at the last build [m].
  double largest_radius() const { return m_largest_radius; }
  std::size_t n_rows() const { return m_row_start.empty() ? 0 : m_row_start.size() - 1; }
  std::size_t n_entries() const { return m_partner.size(); }
  std::uint32_t row_begin(std::size_t row) const { return m_row_start[row]; }
  std::uint32_t row_end(std::size_t row) const { return m_row_start[row + 1]; }
  std::uint32_t partner(std::size_t entry) const { return m_partner[entry]; }
  // The tangential spring ξ of an entry [m]. Stored in single precision: |ξ| is at most μ F_n / k_t
  // (micrometres), so the float's 6e-8 relative rounding is far below anything the contact law
  // resolves, and it saves 12 bytes per entry (the memory target of the 250k-particle bed).
  Vec3 displacement(std::size_t entry) const {
    const SpringStore& s = m_displacement[entry];
    return {{double(s.c[0]), double(s.c[1]), double(s.c[2])}};
  }
  void set_displacement(std::size_t entry, const Vec3& spring) {
    m_displacement[entry] = {{float(spring[0]), float(spring[1]), float(spring[2])}};
  }
  bool in_contact(std::size_t entry) const { return m_in_contact[entry] != 0; }
  // Changes an entry's flag; the row's order is restored only by order_row.
  void set_in_contact(std::size_t entry, bool touching) { m_in_contact[entry] = touching ? 1 : 0; }
  // End of the row's leading entries in contact: [row_begin, contacts_end) touch, the rest do not.
  std::uint32_t contacts_end(std::size_t row) const { return m_row_start[row] + m_contact_count[row]; }
  // Puts the row's entries in contact first, each part in ascending partner order.
  void order_row(std::size_t row);
  std::int64_t n_builds() const { return m_n_builds; }

  // First slot of block b (b = 0 .. n_blocks); block b is [block_start(b), block_start(b + 1)).
  std::uint32_t block_start(int block) const { return m_block_start[block]; }
  bool blocks_are_independent() const { return m_blocks_are_independent; }

  // Heap bytes held by the list (for the memory report).
  std::size_t bytes() const;

 private:
  // Rows, springs and blocks from m_reference_position: the one code path of build and restore.
  void build_from_reference(const Particles& particles, std::span<const Wall> walls, const CellGrid& grid,
                            std::span<const ContactRecord> history);
  void search(const Particles& particles, std::span<const Wall> walls, const CellGrid& grid);
  void restore_history(const Particles& particles, std::span<const ContactRecord> history);
  void cut_blocks();

  struct SpringStore {
    float c[3];
  };

  double m_skin;
  double m_largest_radius = 0.0;
  std::vector<std::uint32_t> m_row_start;
  std::vector<std::uint32_t> m_partner;
  std::vector<SpringStore> m_displacement;
  std::vector<std::uint8_t> m_in_contact;
  std::vector<std::uint32_t> m_contact_count;  // entries in contact per row
  std::vector<float> m_reference_position;     // x, y, z per slot at the build; float suffices for skin/2
  std::vector<std::uint32_t> m_block_start;
  bool m_blocks_are_independent = false;
  std::int64_t m_n_builds = 0;
};

}  // namespace freeboard::dem
