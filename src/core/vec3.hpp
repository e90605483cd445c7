// Vec3: a plain 3-vector of doubles with the arithmetic the kernels need.
//
// Used for positions [m], velocities [m/s], forces [N] and every other Cartesian quantity. Deliberately
// a plain aggregate (no expression templates) so that the compiler sees through it and vectorises the
// particle loops. Component access is by Axis (core/axis.hpp) or by index, never by named members.
#pragma once

#include <cmath>

namespace freeboard {

struct Vec3 {
  double c[3] = {0.0, 0.0, 0.0};

  constexpr double& operator[](int axis) { return c[axis]; }
  constexpr double operator[](int axis) const { return c[axis]; }

  constexpr Vec3& operator+=(const Vec3& o) {
    c[0] += o.c[0];
    c[1] += o.c[1];
    c[2] += o.c[2];
    return *this;
  }
  constexpr Vec3& operator-=(const Vec3& o) {
    c[0] -= o.c[0];
    c[1] -= o.c[1];
    c[2] -= o.c[2];
    return *this;
  }
  constexpr Vec3& operator*=(double s) {
    c[0] *= s;
    c[1] *= s;
    c[2] *= s;
    return *this;
  }
  friend constexpr bool operator==(const Vec3&, const Vec3&) = default;
};

constexpr Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
constexpr Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
constexpr Vec3 operator-(const Vec3& a) { return {{-a.c[0], -a.c[1], -a.c[2]}}; }
constexpr Vec3 operator*(double s, Vec3 a) { return a *= s; }
constexpr Vec3 operator*(Vec3 a, double s) { return a *= s; }

constexpr double dot(const Vec3& a, const Vec3& b) { return a.c[0] * b.c[0] + a.c[1] * b.c[1] + a.c[2] * b.c[2]; }
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {{a.c[1] * b.c[2] - a.c[2] * b.c[1], a.c[2] * b.c[0] - a.c[0] * b.c[2], a.c[0] * b.c[1] - a.c[1] * b.c[0]}};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

}  // namespace freeboard
