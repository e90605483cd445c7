// ContactRecord: one contact's history in a form that does not depend on slots or neighbour lists.
//
// The tangential spring of a contact (docs/model.md §4) is path dependent, so it must survive neighbour
// list rebuilds, particle re-sorts and checkpoints. Records name particles by stable id; the stored
// displacement is that of `first` relative to `second` (the partner sees its negative). A wall
// contact has `second == wall_partner(wall_index)`.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "dem/particles.hpp"

namespace freeboard::dem {

struct ContactRecord {
  ParticleId first = 0;
  ParticleId second = 0;
  Vec3 tangential_displacement;  // [m]
};

// Wall partners use ids from the top of the id range, which particles never reach.
constexpr ParticleId wall_partner(int wall_index) { return ParticleId(0xFFFFFF00u) + ParticleId(wall_index); }
constexpr bool is_wall_partner(ParticleId partner) { return partner >= ParticleId(0xFFFFFF00u); }

}  // namespace freeboard::dem
