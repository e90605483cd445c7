// Contact forces: the coloured block loop and the per-row kernel shared by particles and walls, written
// once for both contact laws (a template on the law's evaluator).
#include "dem/contact_forces.hpp"

#include <algorithm>

namespace freeboard::dem {

namespace {

// The constants of a row's equal pair and of its walls for the last particle they were computed for:
// they depend on its species, mass and radius only, so in a bed of few sizes consecutive rows share
// them and skip the square roots and the damping-table lookups of computing them again.
struct RowConstants {
  std::uint16_t species = 0;
  double mass = -1.0, radius = -1.0;
  PairConstants equal_pair{}, wall_pair{};
};

// The contacts of one row i: its particle's state and law constants loaded once, the row's force and
// torque and its tallies accumulated locally. Partner forces are written directly (the colouring makes
// that safe). `per_species`: the evaluators are picked by the species of i and of the partner (from the
// row of species i in the table); otherwise the one pair of evaluators serves every contact, and the
// loop is the one of a single law.
template <typename Law, bool per_species>
class RowForces {
 public:
  RowForces(std::uint32_t i, Particles& particles, std::span<const Wall> walls, const ContactLawPair<Law>& laws,
            double time_step, double largest_overlap, double largest_radius, RowConstants& constants, Vec3* wall_force)
      : m_species_row(per_species ? laws.species_pairs.data() + std::size_t(particles.species[i]) * laws.n_species
                                  : nullptr),
        m_species(per_species ? particles.species.data() : nullptr),
        m_wall_law(per_species ? &laws.species_walls[particles.species[i]] : &laws.particle_wall),
        m_species_i(per_species ? particles.species[i] : 0),
        m_position(particles.position.data()),
        m_velocity(particles.velocity.data()),
        m_angular_velocity(particles.angular_velocity.data()),
        m_radius(particles.radius.data()),
        m_mass(particles.mass.data()),
        m_frozen(particles.has_frozen() ? particles.frozen.data() : nullptr),
        m_force(particles.force.data()),
        m_torque(particles.torque.data()),
        m_wall_force(wall_force),
        m_walls(walls),
        m_laws(laws),
        m_time_step(time_step),
        m_xi(m_position[i]),
        m_vi(m_velocity[i]),
        m_wi(m_angular_velocity[i]),
        m_ri(m_radius[i]),
        m_mi(m_mass[i]),
        m_farthest_touch_squared((m_ri + largest_radius) * (m_ri + largest_radius)),
        m_i_frozen(particles.is_frozen(i)),
        m_largest_overlap(largest_overlap) {
    // The constants of a pair of equal partners and of the walls, computed once per row (or taken from
    // the previous row's): in a monodisperse bed this saves a division and a square root per contact.
    if (constants.species != m_species_i || constants.mass != m_mi || constants.radius != m_ri)
      constants = {m_species_i, m_mi, m_ri, own_species_law().pair(0.5 * m_mi, 0.5 * m_ri),
                   wall_law().pair(m_mi, m_ri)};
    m_equal_pair = constants.equal_pair;
    m_wall_pair = constants.wall_pair;
  }

  // Adds the force of one entry whose flag is `was_in_contact` (known per part of the row, so the
  // compiler specialises the two loops). Returns whether the contact began or ended.
  template <bool was_in_contact>
  bool add(NeighbourList& list, std::uint32_t entry) {
    const std::uint32_t j = list.partner(entry);
    const bool is_wall = is_wall_partner(j);
    Vec3 normal, relative_velocity, relative_spin = m_wi;
    double overlap, partner_radius = 0.0;
    PairConstants pair;
    const Law* law;
    if (is_wall) {
      const Wall& wall = m_walls[j - wall_partner(0)];
      overlap = m_ri - dot(m_xi - wall.point, wall.normal);
      if (!was_in_contact && overlap <= 0.0) return false;
      normal = -wall.normal;
      relative_velocity = m_vi + cross(m_ri * m_wi, normal);
      pair = m_wall_pair;
      law = &wall_law();
    } else {
      const Vec3 d = m_position[j] - m_xi;
      const double distance_squared = dot(d, d);
      // A near miss farther than i's reach to the largest particle is apart whatever j's radius: most
      // near misses end here without loading it (in a one-size bed this is the exact test).
      if (!was_in_contact && distance_squared >= m_farthest_touch_squared) return false;
      const double rj = m_radius[j];
      const double touching = m_ri + rj;
      if (!was_in_contact && distance_squared >= touching * touching) return false;
      const double distance = std::sqrt(distance_squared);
      normal = (1.0 / distance) * d;
      overlap = touching - distance;
      partner_radius = rj;
      relative_velocity = m_vi - m_velocity[j] + cross(m_ri * m_wi + rj * m_angular_velocity[j], normal);
      law = &partner_law(j);
      pair = pair_constants(*law, j, rj);
      if (law->rolling_friction > 0.0) relative_spin -= m_angular_velocity[j];
    }

    Vec3 force, tangential_force;
    const double normal_speed = dot(relative_velocity, normal);  // > 0 approaching
    const bool touches = overlap > 0.0;
    if (touches) {
      if (is_wall) ++m_n_wall_contacts;
      else ++m_n_contacts;
      m_largest_overlap = std::max(m_largest_overlap, overlap);
      Vec3 spring = list.displacement(entry);
      force =
          law->force(overlap, normal, relative_velocity, pair, m_time_step, !was_in_contact, spring, tangential_force);
      list.set_displacement(entry, spring);
    } else {
      list.set_displacement(entry, Vec3{});
    }
    if (touches != was_in_contact) {
      const double step_fraction = event_step_fraction(overlap, normal_speed, m_time_step);
      Vec3 tangential_jump;
      const Vec3 jump = law->event_jump(normal, relative_velocity, pair, tangential_jump);
      force += (step_fraction - 0.5) * jump;
      tangential_force += (step_fraction - 0.5) * tangential_jump;
      if (law->corrects_event_ramp()) {
        // The ramp term ± (h/2) B2(θ) s of contact_law.hpp, along -n (repulsive).
        const double b2 = event_ramp_weight(step_fraction);
        const double rate = law->event_force_rate(normal, relative_velocity, pair);
        force -= ((touches ? 0.5 : -0.5) * m_time_step * b2 * rate) * normal;
      }
      list.set_in_contact(entry, touches);
    }
    if (touches && law->rolling_friction > 0.0) add_rolling_resistance(*law, j, is_wall, force, normal, relative_spin);

    const Vec3 normal_cross_tangential = cross(normal, tangential_force);
    m_force_i += force;
    m_torque_i += m_ri * normal_cross_tangential;
    if (!is_wall) {
      // Torque on j: R_j (-n) × (-F_t) = R_j n × F_t.
      m_force[j] -= force;
      m_torque[j] += partner_radius * normal_cross_tangential;
    } else {
      m_wall_force_i += force;
    }
    return touches != was_in_contact;
  }

  // Adds the rolling-resistance torque of a contact with total force `force` on i (contact_law.hpp).
  void add_rolling_resistance(const Law& law, std::uint32_t j, bool is_wall, const Vec3& force, const Vec3& normal,
                              const Vec3& relative_spin) {
    const double inertia_i = 0.4 * m_mi * m_ri * m_ri;
    double effective_inertia = inertia_i, effective_radius = m_ri;
    if (!is_wall) {
      const double rj = m_radius[j], inertia_j = 0.4 * m_mass[j] * rj * rj;
      // A frozen partner does not turn: its inertia counts as infinite, like a wall's.
      const bool j_frozen = m_frozen != nullptr && m_frozen[j] != 0;
      effective_inertia = j_frozen     ? inertia_i
                          : m_i_frozen ? inertia_j
                                       : inertia_i * inertia_j / (inertia_i + inertia_j);
      effective_radius = m_ri * rj / (m_ri + rj);
    }
    const Vec3 torque = rolling_resistance_torque(law.rolling_friction, effective_radius, std::fabs(dot(force, normal)),
                                                  relative_spin, effective_inertia, m_time_step);
    m_torque_i += torque;
    if (!is_wall) m_torque[j] -= torque;
  }

  // Adds the row's own force and torque and its tallies.
  void finish(std::uint32_t i, ContactStatistics& statistics) const {
    m_force[i] += m_force_i;
    m_torque[i] += m_torque_i;
    if (m_wall_force != nullptr) m_wall_force[i] += m_wall_force_i;
    statistics.n_contacts += m_n_contacts;
    statistics.n_wall_contacts += m_n_wall_contacts;
    statistics.largest_overlap = m_largest_overlap;
  }

 private:
  // The constants of the pair (i, j): m_eff = m_i m_j / (m_i + m_j), or the mass of the moving one when
  // the other is frozen (a partner of infinite mass, like a wall); R_eff = R_i R_j / (R_i + R_j).
  // The row's equal pair is reused only for a partner of i's own species (its law).
  PairConstants pair_constants(const Law& law, std::uint32_t j, double rj) const {
    const double mj = m_mass[j];
    const bool j_frozen = m_frozen != nullptr && m_frozen[j] != 0;
    const double effective_radius = m_ri * rj / (m_ri + rj);
    if (m_i_frozen || j_frozen) return law.pair(j_frozen ? m_mi : mj, effective_radius);
    bool is_equal = mj == m_mi && rj == m_ri;
    if constexpr (per_species) is_equal = is_equal && &law == &own_species_law();
    return is_equal ? m_equal_pair : law.pair(m_mi * mj / (m_mi + mj), effective_radius);
  }

  // The evaluator of i with partner j, of i with a partner of its own species, and of i on a wall.
  const Law& partner_law(std::uint32_t j) const {
    if constexpr (per_species) return m_species_row[m_species[j]];
    else return m_laws.particle_particle;
  }
  const Law& own_species_law() const {
    if constexpr (per_species) return m_species_row[m_species_i];
    else return m_laws.particle_particle;
  }
  const Law& wall_law() const {
    if constexpr (per_species) return *m_wall_law;
    else return m_laws.particle_wall;
  }

  const Law* m_species_row;        // per_species: the evaluators of species i with each species
  const std::uint16_t* m_species;  // per_species: Particles::species
  const Law* m_wall_law;           // of species i on a wall
  std::uint16_t m_species_i;

  // Raw restrict pointers: the contact-flag store is a byte store, which may alias anything, so through
  // the vectors the compiler would reload every array's address after it, once per contact.
  const Vec3* __restrict m_position;
  const Vec3* __restrict m_velocity;
  const Vec3* __restrict m_angular_velocity;
  const double* __restrict m_radius;
  const double* __restrict m_mass;
  const std::uint8_t* m_frozen;  // null when no particle is frozen
  Vec3* __restrict m_force;
  Vec3* __restrict m_torque;
  Vec3* __restrict m_wall_force;  // may be null
  std::span<const Wall> m_walls;
  const ContactLawPair<Law>& m_laws;
  double m_time_step;
  Vec3 m_xi, m_vi, m_wi;
  double m_ri, m_mi;
  double m_farthest_touch_squared;  // (R_i + the largest radius)^2
  bool m_i_frozen;
  PairConstants m_equal_pair, m_wall_pair;
  Vec3 m_force_i, m_torque_i, m_wall_force_i;
  // Row-local tallies: updating `statistics` through a reference would force a store and reload per
  // contact, since the compiler cannot rule out that it aliases the force arrays.
  std::int64_t m_n_contacts = 0, m_n_wall_contacts = 0;
  double m_largest_overlap;
};

// Forces of the contacts in row i: the entries in contact at the last evaluation, then the near
// misses (see NeighbourList), after which the row is reordered if a contact began or ended.
template <typename Law, bool per_species>
void add_row_forces(std::uint32_t i, Particles& particles, NeighbourList& list, std::span<const Wall> walls,
                    const ContactLawPair<Law>& laws, double time_step, ContactStatistics& statistics,
                    RowConstants& constants, Vec3* wall_force) {
  RowForces<Law, per_species> row(i, particles, walls, laws, time_step, statistics.largest_overlap,
                                  list.largest_radius(), constants, wall_force);
  bool order_changed = false;
  const std::uint32_t contacts_end = list.contacts_end(i);
  for (std::uint32_t entry = list.row_begin(i); entry < contacts_end; ++entry)
    order_changed |= row.template add<true>(list, entry);
  for (std::uint32_t entry = contacts_end; entry < list.row_end(i); ++entry)
    order_changed |= row.template add<false>(list, entry);
  if (order_changed) list.order_row(i);
  row.finish(i, statistics);
}

// Asks the memory system for the partner state that row `row` will read. Slots are sorted by cell in
// x-major order, so the partners in the next column of cells lie a column's worth of slots ahead of the
// rows being worked on, beyond the reach of the hardware's stream prefetch; their first touch in a step
// would wait for main memory (the hint saved 4 % of the fluidised bed's DEM step on one thread).
// Contacts read the partner's whole state and write its force and torque; near misses read its centre.
void prefetch_partners(const NeighbourList& list, const Particles& particles, std::uint32_t row) {
  const std::uint32_t contacts_end = list.contacts_end(row), row_end = list.row_end(row);
  for (std::uint32_t entry = list.row_begin(row); entry < row_end; ++entry) {
    const std::uint32_t j = list.partner(entry);
    if (is_wall_partner(j)) continue;
    __builtin_prefetch(&particles.position[j]);
    if (entry >= contacts_end) continue;
    __builtin_prefetch(&particles.velocity[j]);
    __builtin_prefetch(&particles.angular_velocity[j]);
    __builtin_prefetch(&particles.force[j], 1);
    __builtin_prefetch(&particles.torque[j], 1);
  }
}

// Rows ahead of the one being worked on whose partners are prefetched: about one main-memory latency.
constexpr std::uint32_t prefetch_distance = 8;

void merge(ContactStatistics& into, const ContactStatistics& part) {
  into.n_contacts += part.n_contacts;
  into.n_wall_contacts += part.n_wall_contacts;
  into.largest_overlap = std::max(into.largest_overlap, part.largest_overlap);
}

template <typename Law, bool per_species>
ContactStatistics add_forces_of_law(Particles& particles, NeighbourList& list, std::span<const Wall> walls,
                                    const ContactLawPair<Law>& laws, double time_step, Vec3* wall_force) {
  ContactStatistics total;
  const bool concurrent = list.blocks_are_independent();
  for (int colour = 0; colour < 2; ++colour) {
#pragma omp parallel if (concurrent)
    {
      ContactStatistics mine;
      RowConstants constants;
#pragma omp for schedule(dynamic, 1) nowait
      for (int block = colour; block < NeighbourList::n_blocks; block += 2)
        for (std::uint32_t i = list.block_start(block); i < list.block_start(block + 1); ++i) {
          if (i + prefetch_distance < list.block_start(block + 1))
            prefetch_partners(list, particles, i + prefetch_distance);
          add_row_forces<Law, per_species>(i, particles, list, walls, laws, time_step, mine, constants, wall_force);
        }
#pragma omp critical(freeboard_contact_statistics)
      merge(total, mine);
    }
  }
  return total;
}

}  // namespace

ContactStatistics add_contact_forces(Particles& particles, NeighbourList& list, std::span<const Wall> walls,
                                     const ContactLaws& laws, double time_step, Vec3* wall_force) {
  if (laws.is_per_species())
    return add_forces_of_law<LinearSpringDashpot, true>(particles, list, walls, laws, time_step, wall_force);
  return add_forces_of_law<LinearSpringDashpot, false>(particles, list, walls, laws, time_step, wall_force);
}

ContactStatistics add_contact_forces(Particles& particles, NeighbourList& list, std::span<const Wall> walls,
                                     const HertzContactLaws& laws, double time_step, Vec3* wall_force) {
  if (laws.is_per_species())
    return add_forces_of_law<HertzMindlin, true>(particles, list, walls, laws, time_step, wall_force);
  return add_forces_of_law<HertzMindlin, false>(particles, list, walls, laws, time_step, wall_force);
}

}  // namespace freeboard::dem
