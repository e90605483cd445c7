// ListedParticle: one particle of a bed stated particle by particle (the case's [[particle]] entries or
// its particles.file), and the Particles such a list makes.
//
// Each entry gives the centre [m], velocity [m/s], angular velocity [rad/s], diameter [m], density
// [kg/m^3], species index and whether it is frozen; a moving or overlapping start is stated as it is.
// The checks (inside the domain, positive and finite values) belong to whoever reads the list, so that
// their messages can name the file and row or the case key.
#pragma once

#include <cstdint>
#include <span>

#include "core/vec3.hpp"
#include "dem/particles.hpp"

namespace freeboard::dem {

struct ListedParticle {
  Vec3 position{};
  Vec3 velocity{};
  Vec3 angular_velocity{};
  double diameter = 0.0;
  double density = 0.0;
  std::uint16_t species = 0;
  bool frozen = false;
  friend bool operator==(const ListedParticle&, const ListedParticle&) = default;
};

// The particles of the list in its order, ids 0..n-1, mass from diameter and density, frozen ones held.
Particles particles_from_list(std::span<const ListedParticle> list);

}  // namespace freeboard::dem
