// The slab's walls, one pair per axis, built by one loop over the axes.
#include "dem/walls.hpp"

#include "core/axis.hpp"

namespace freeboard::dem {

std::vector<Wall> slab_walls(const Vec3& size, bool lid) {
  std::vector<Wall> walls;
  static constexpr const char* low_names[3] = {"left", "bottom", "front"};
  static constexpr const char* high_names[3] = {"right", "lid", "back"};
  for (Axis axis : all_axes) {
    const int a = index(axis);
    Vec3 inward;
    inward[a] = 1.0;
    walls.push_back({low_names[a], Vec3{}, inward});
    if (axis == Axis::y && !lid) continue;
    Vec3 far_point;
    far_point[a] = size[a];
    walls.push_back({high_names[a], far_point, -inward});
  }
  return walls;
}

}  // namespace freeboard::dem
