// NeighbourList: linked-cell build (threaded over contiguous slot chunks, so the rows are the same for
// any thread count), the displacement trigger and the id-keyed transfer of contact history.
#include "dem/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "core/error.hpp"

namespace freeboard::dem {

namespace {

// Signed distance [m] from a particle centre to a wall plane, positive inside the domain.
double wall_distance(const Wall& wall, const Vec3& position) { return dot(position - wall.point, wall.normal); }

}  // namespace

void NeighbourList::build(const Particles& particles, std::span<const Wall> walls, const CellGrid& grid,
                          std::span<const ContactRecord> history) {
  const std::size_t n = particles.size();
  FREEBOARD_CHECK(n < std::size_t(wall_partner(0)), SolverError, "neighbour list: too many particles " << n);
  // The rows are a function of the float-rounded reference positions only, so that a run restored from
  // a checkpoint (which stores them) rebuilds exactly the same rows at exactly the same steps.
  m_reference_position.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) m_reference_position[3 * i + a] = float(particles.position[i][a]);
  build_from_reference(particles, walls, grid, history);
}

void NeighbourList::restore(const Particles& particles, std::span<const Wall> walls, const CellGrid& grid,
                            std::span<const ContactRecord> history, std::span<const float> reference_position) {
  FREEBOARD_CHECK(reference_position.size() == 3 * particles.size(), SolverError,
                  "neighbour list: " << reference_position.size() / 3 << " reference positions for " << particles.size()
                                     << " particles");
  m_reference_position.assign(reference_position.begin(), reference_position.end());
  build_from_reference(particles, walls, grid, history);
}

void NeighbourList::build_from_reference(const Particles& particles, std::span<const Wall> walls, const CellGrid& grid,
                                         std::span<const ContactRecord> history) {
  search(particles, walls, grid);
  restore_history(particles, history);
  m_contact_count.assign(n_rows(), 0);
#pragma omp parallel for schedule(static)
  for (std::size_t row = 0; row < n_rows(); ++row) order_row(row);
  cut_blocks();
  ++m_n_builds;
}

namespace {

// A particle as the search sees it: the reference centre (single precision, as stored) and the radius
// side by side, so that testing a candidate touches one cache line instead of two; 24 bytes, as the
// double-precision centre alone would be.
struct SearchSphere {
  float centre[3];
  double radius;
  Vec3 centre_in_double() const { return {{double(centre[0]), double(centre[1]), double(centre[2])}}; }
};

// Sorts a row's few partners; they arrive nearly sorted (cells in lattice order, slots sorted by cell),
// which is the insertion sort's best case.
void sort_few(std::uint32_t* first, std::uint32_t* last) {
  for (std::uint32_t* e = first + (first != last); e < last; ++e)
    for (std::uint32_t* k = e; k > first && k[0] < k[-1]; --k) std::swap(k[0], k[-1]);
}

}  // namespace

void NeighbourList::search(const Particles& particles, std::span<const Wall> walls, const CellGrid& grid) {
  const std::size_t n = particles.size();
  std::vector<SearchSphere> spheres(n);
  std::vector<std::array<int, 3>> cells(n);
  double largest_radius = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest_radius)
  for (std::size_t i = 0; i < n; ++i) {
    const float* reference = &m_reference_position[3 * i];
    spheres[i] = {{reference[0], reference[1], reference[2]}, particles.radius[i]};
    cells[i] = grid.coordinates_of(spheres[i].centre_in_double());
    largest_radius = std::max(largest_radius, particles.radius[i]);
  }
  m_largest_radius = largest_radius;
  const CellBins bins = grid.bin(cells);
  // Freed before the rows are built, when the build's memory peaks (12 bytes a particle of the 500 the
  // engine may hold); a row recomputes its own cell from its centre.
  std::vector<std::array<int, 3>>().swap(cells);
  const auto& n_cells = grid.n_cells();

  // Each thread builds the rows of one contiguous chunk of slots; chunks are concatenated in order.
  const int n_threads = omp_get_max_threads();
  std::vector<std::vector<std::uint32_t>> chunk_partners(n_threads), chunk_lengths(n_threads);
  // Reserved by the main thread (see export_history: the workers' malloc arenas), with room for eight
  // partners per particle, more than a settled bed's 6.5 with walls.
  for (int thread = 0; thread < n_threads; ++thread) {
    const std::size_t rows = n * (thread + 1) / n_threads - n * thread / n_threads;
    chunk_partners[thread].reserve(rows * 8);
    chunk_lengths[thread].reserve(rows);
  }
#pragma omp parallel num_threads(n_threads)
  {
    const int thread = omp_get_thread_num();
    const std::size_t first = n * thread / n_threads, last = n * (thread + 1) / n_threads;
    auto& partners = chunk_partners[thread];
    auto& lengths = chunk_lengths[thread];
    std::vector<std::uint32_t> row;  // the row's candidates; accepted ones are kept at the front
    for (std::size_t i = first; i < last; ++i) {
      const double own_radius = spheres[i].radius;
      const Vec3 own_centre = spheres[i].centre_in_double();
      const auto centre = grid.coordinates_of(own_centre);
      std::size_t n_accepted = 0;
      for (int dx = -1; dx <= 1; ++dx) {
        const int cx = centre[0] + dx;
        if (cx < 0 || cx >= n_cells[0]) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          const int cy = centre[1] + dy;
          if (cy < 0 || cy >= n_cells[1]) continue;
          for (int dz = -1; dz <= 1; ++dz) {
            const int cz = centre[2] + dz;
            if (cz < 0 || cz >= n_cells[2]) continue;
            const std::span<const std::uint32_t> cell = bins.members_of({cx, cy, cz});
            // Members ascend within a cell: the partners j > i are a tail of it.
            const auto tail = std::upper_bound(cell.begin(), cell.end(), std::uint32_t(i));
            if (row.size() < n_accepted + std::size_t(cell.end() - tail)) row.resize(2 * (n_accepted + cell.size()));
            // Written every time, kept when it is close: whether a candidate is close is a coin toss
            // for the branch predictor.
            for (auto j = tail; j != cell.end(); ++j) {
              const SearchSphere& other = spheres[*j];
              const Vec3 d = other.centre_in_double() - own_centre;
              const double reach = own_radius + other.radius + m_skin;
              row[n_accepted] = *j;
              n_accepted += dot(d, d) < reach * reach ? 1 : 0;
            }
          }
        }
      }
      sort_few(row.data(), row.data() + n_accepted);
      const std::size_t row_first = partners.size();
      partners.insert(partners.end(), row.begin(), row.begin() + std::ptrdiff_t(n_accepted));
      for (std::size_t w = 0; w < walls.size(); ++w)
        if (wall_distance(walls[w], own_centre) < own_radius + m_skin) partners.push_back(wall_partner(int(w)));
      lengths.push_back(std::uint32_t(partners.size() - row_first));
    }
  }

  m_row_start.assign(n + 1, 0);
  std::size_t total = 0, row = 0;
  for (int t = 0; t < n_threads; ++t) {
    for (std::uint32_t length : chunk_lengths[t]) {
      total += length;
      m_row_start[++row] = std::uint32_t(total);
    }
  }
  m_partner.clear();
  m_partner.reserve(total);
  for (int t = 0; t < n_threads; ++t) {
    m_partner.insert(m_partner.end(), chunk_partners[t].begin(), chunk_partners[t].end());
    std::vector<std::uint32_t>().swap(chunk_partners[t]);
  }
  m_displacement.assign(total, SpringStore{{0.0f, 0.0f, 0.0f}});
  m_in_contact.assign(total, 0);
}

void NeighbourList::restore_history(const Particles& particles, std::span<const ContactRecord> history) {
  if (history.empty()) return;
  ParticleId largest_id = 0;
  for (ParticleId id : particles.id) largest_id = std::max(largest_id, id);
  constexpr std::uint32_t absent = 0xFFFFFFFFu;
  std::vector<std::uint32_t> slot_of(std::size_t(largest_id) + 1, absent);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < particles.size(); ++i) slot_of[particles.id[i]] = std::uint32_t(i);

#pragma omp parallel for schedule(static)
  for (std::size_t r = 0; r < history.size(); ++r) {
    // The records name distinct pairs (export_history writes each contact once), so each sets its own
    // entry and they can go in parallel.
    const ContactRecord& record = history[r];
    if (record.first > largest_id || slot_of[record.first] == absent) continue;
    std::uint32_t row = slot_of[record.first];
    std::uint32_t wanted;
    Vec3 displacement = record.tangential_displacement;
    if (is_wall_partner(record.second)) {
      wanted = record.second;
    } else {
      if (record.second > largest_id || slot_of[record.second] == absent) continue;
      wanted = slot_of[record.second];
      // The pair is stored in the row of the lower slot; the spring seen from the other side is -ξ.
      if (wanted < row) {
        std::swap(wanted, row);
        displacement = -displacement;
      }
    }
    for (std::uint32_t entry = m_row_start[row]; entry < m_row_start[row + 1]; ++entry) {
      if (m_partner[entry] == wanted) {
        set_displacement(entry, displacement);
        m_in_contact[entry] = 1;
        break;
      }
    }
  }
}

void NeighbourList::order_row(std::size_t row) {
  const std::uint32_t begin = m_row_start[row], end = m_row_start[row + 1];
  // Sort key: contacts before near misses, then the partner; rows hold a handful of entries, so an
  // insertion sort that moves the three arrays together is the cheapest.
  auto comes_before = [this](std::uint32_t a, std::uint32_t b) {
    if (m_in_contact[a] != m_in_contact[b]) return m_in_contact[a] > m_in_contact[b];
    return m_partner[a] < m_partner[b];
  };
  std::uint32_t n_touching = 0;
  for (std::uint32_t e = begin; e < end; ++e) {
    n_touching += m_in_contact[e];
    for (std::uint32_t k = e; k > begin && comes_before(k, k - 1); --k) {
      std::swap(m_partner[k], m_partner[k - 1]);
      std::swap(m_displacement[k], m_displacement[k - 1]);
      std::swap(m_in_contact[k], m_in_contact[k - 1]);
    }
  }
  m_contact_count[row] = n_touching;
}

void NeighbourList::cut_blocks() {
  const std::size_t n = n_rows();
  m_block_start.resize(n_blocks + 1);
  for (int b = 0; b <= n_blocks; ++b) m_block_start[b] = std::uint32_t(n * std::size_t(b) / n_blocks);
  bool independent = true;
#pragma omp parallel for schedule(static) reduction(&& : independent)
  for (int b = 0; b < n_blocks; ++b) {
    const std::uint32_t limit = b + 2 <= n_blocks ? m_block_start[b + 2] : std::uint32_t(n);
    // An empty block would let blocks b-1 and b+1 (same colour as each other) touch the same slots.
    bool block_is_independent = m_block_start[b + 1] != m_block_start[b];
    for (std::uint32_t i = m_block_start[b]; i < m_block_start[b + 1] && block_is_independent; ++i)
      for (std::uint32_t e = m_row_start[i]; e < m_row_start[i + 1]; ++e)
        if (!is_wall_partner(m_partner[e]) && m_partner[e] >= limit) {
          block_is_independent = false;
          break;
        }
    independent = independent && block_is_independent;
  }
  m_blocks_are_independent = independent;
}

bool NeighbourList::needs_rebuild(const Particles& particles) const {
  if (m_row_start.size() != particles.size() + 1) return true;
  const double limit = 0.25 * m_skin * m_skin;
  const std::size_t n = particles.size();
  int moved_too_far = 0;
#pragma omp parallel for reduction(max : moved_too_far) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double squared = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double d = particles.position[i][a] - double(m_reference_position[3 * i + a]);
      squared += d * d;
    }
    // Written so that a NaN position also asks for a rebuild, whose health check then reports it.
    if (!(squared <= limit)) moved_too_far = 1;
  }
  return moved_too_far != 0;
}

std::vector<ContactRecord> NeighbourList::export_history(const Particles& particles) const {
  // Each thread takes one contiguous run of rows: it counts its contacts, then writes them at its
  // offset, so the records come out in slot order for any thread count and are allocated once (they
  // are alive through the rebuild, at its peak memory).
  const int n_threads = omp_get_max_threads();
  const std::size_t n = n_rows();
  std::vector<std::size_t> offset(std::size_t(n_threads) + 1, 0);
  const auto first_row_of = [&](int thread) { return n * std::size_t(thread) / std::size_t(n_threads); };
#pragma omp parallel num_threads(n_threads)
  {
    const int thread = omp_get_thread_num();
    const std::size_t first_row = first_row_of(thread), last_row = first_row_of(thread + 1);
    std::size_t count = 0;
    if (last_row > first_row)
      for (std::uint32_t e = m_row_start[first_row]; e < m_row_start[last_row]; ++e) count += m_in_contact[e];
    offset[std::size_t(thread) + 1] = count;
  }
  for (int t = 0; t < n_threads; ++t) offset[std::size_t(t) + 1] += offset[std::size_t(t)];
  // Allocated here, by the main thread: memory a worker allocates goes to its own malloc arena, which
  // the main thread's later allocations cannot reuse, and the build's peak would grow with the threads.
  std::vector<ContactRecord> records(offset.back());
#pragma omp parallel num_threads(n_threads)
  {
    const int thread = omp_get_thread_num();
    const std::size_t first_row = first_row_of(thread), last_row = first_row_of(thread + 1);
    std::size_t k = offset[std::size_t(thread)];
    for (std::size_t i = first_row; i < last_row; ++i) {
      for (std::uint32_t e = m_row_start[i]; e < m_row_start[i + 1]; ++e) {
        if (!m_in_contact[e]) continue;
        const std::uint32_t j = m_partner[e];
        records[k++] = {particles.id[i], is_wall_partner(j) ? j : particles.id[j], displacement(e)};
      }
    }
  }
  return records;
}

std::size_t NeighbourList::bytes() const {
  return m_row_start.capacity() * sizeof(std::uint32_t) + m_partner.capacity() * sizeof(std::uint32_t) +
         m_displacement.capacity() * sizeof(SpringStore) + m_in_contact.capacity() +
         m_contact_count.capacity() * sizeof(std::uint32_t) + m_reference_position.capacity() * sizeof(float) +
         m_block_start.capacity() * sizeof(std::uint32_t);
}

}  // namespace freeboard::dem
