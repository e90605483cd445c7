// Planar walls: the pseudo-2D slab of the reference bed.
//
// A wall is a point and a unit normal pointing into the domain; a particle of radius R at x touches it
// when its distance h = (x - point)·normal is below R. The slab has left/right walls at x = 0 and
// x = width, front/back walls at z = 0 and z = thickness (9.6 mm in the paper), a bottom wall (the
// distributor plate, impermeable to particles) at y = 0 and an optional lid at y = height.
#pragma once

#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace freeboard::dem {

struct Wall {
  std::string name;
  Vec3 point;   // any point of the plane [m]
  Vec3 normal;  // unit normal into the domain
};

// The walls of the box [0, size] (y vertical); the top wall only when `lid` is true.
std::vector<Wall> slab_walls(const Vec3& size, bool lid);

}  // namespace freeboard::dem
