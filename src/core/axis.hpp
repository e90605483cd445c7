// Axis: the three Cartesian directions as one loopable type.
//
// Every routine that treats x, y and z alike loops over `all_axes` instead of being written three times
// (STYLE.md principle 3). By convention in Freeboard, y is the vertical (gravity points along -y in the
// reference bed), x the bed width and z the bed thickness (the 9.6 mm slab direction).
#pragma once

#include <array>

namespace freeboard {

enum class Axis : int { x = 0, y = 1, z = 2 };

inline constexpr std::array<Axis, 3> all_axes = {Axis::x, Axis::y, Axis::z};

constexpr int index(Axis axis) { return static_cast<int>(axis); }
constexpr const char* name(Axis axis) { return axis == Axis::x ? "x" : axis == Axis::y ? "y" : "z"; }

}  // namespace freeboard
