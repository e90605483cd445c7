// Contact forces: the one pair loop over the neighbour list, for particle-particle and particle-wall.
//
// Adds to Particles::force and ::torque (callers zero them first, so that other forces such as gas
// drag can be accumulated in the same arrays) the forces of a contact law (the linear spring-dashpot
// of contact_law.hpp or the Hertz-Mindlin law of hertz_mindlin.hpp), updating each pair's tangential
// spring in the neighbour list, the one-off impulse correction of a contact that began or ended
// within the step (contact_law.hpp) and, with μ_r > 0, the rolling-resistance torque. A pair of particles is visited once
// (half list); the force on j is minus the force on i, so linear momentum is conserved to round-off.
// Each row is walked in its two parts (NeighbourList): the contacts of the last evaluation, which are
// evaluated without a test, then the near misses, which are skipped unless they now touch. Mixing the
// two in one loop cost a mispredicted branch on about every second entry (a fifth of the step time, measured).
//
// Threads: the slots are cut into NeighbourList::n_blocks blocks and processed in two colours (even
// blocks, then odd blocks). When every partner of block b lies in blocks b and b + 1, blocks of one
// colour never write the same particle and run concurrently; otherwise they run one after another in
// the same order. Either way each particle receives its contributions in the same order, so the
// forces are bitwise the same for any number of threads.
#pragma once

#include <span>
#include <variant>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/hertz_mindlin.hpp"
#include "dem/neighbour_list.hpp"
#include "dem/particles.hpp"
#include "dem/walls.hpp"

namespace freeboard::dem {

// The evaluators of one law for particle-particle and particle-wall contacts. Where species set contact
// values of their own (species_contact.hpp), the evaluators of every pair of species are built once:
// species_pairs[a * n_species + b] for species a and b, species_walls[a] for species a on a wall; the
// force loop then picks them by Particles::species. Empty, the two evaluators serve every contact.
template <typename Law>
struct ContactLawPair {
  Law particle_particle;
  Law particle_wall;
  std::uint32_t n_species = 0;
  std::vector<Law> species_pairs{};
  std::vector<Law> species_walls{};

  bool is_per_species() const { return n_species > 0; }
  // Calls `apply` on every evaluator (to set their spring stepping).
  template <typename Apply>
  void for_each_law(Apply apply) {
    apply(particle_particle);
    apply(particle_wall);
    for (Law& law : species_pairs) apply(law);
    for (Law& law : species_walls) apply(law);
  }
};
using ContactLaws = ContactLawPair<LinearSpringDashpot>;
using HertzContactLaws = ContactLawPair<HertzMindlin>;
using AnyContactLaws = std::variant<ContactLaws, HertzContactLaws>;

struct ContactStatistics {
  std::int64_t n_contacts = 0;  // particle-particle pairs in contact
  std::int64_t n_wall_contacts = 0;
  double largest_overlap = 0.0;  // [m]
};

// Adds contact forces [N] and torques [N m] for the step of length time_step [s] (for the springs).
// When `wall_force` is given (one entry per slot), the walls' share of each particle's contact force is
// added to it as well [N]; the forces themselves are the same either way.
ContactStatistics add_contact_forces(Particles& particles, NeighbourList& list, std::span<const Wall> walls,
                                     const ContactLaws& laws, double time_step, Vec3* wall_force = nullptr);
ContactStatistics add_contact_forces(Particles& particles, NeighbourList& list, std::span<const Wall> walls,
                                     const HertzContactLaws& laws, double time_step, Vec3* wall_force = nullptr);

}  // namespace freeboard::dem
