// BoundaryConditions: what the gas sees on each of the six sides of the box, as plain data.
//
// A side is a wall (no-slip, optionally moving tangentially, or free-slip), an inflow of prescribed
// superficial velocity made of segments (docs/model.md §15: the distributor at U_mf and the orifice at the
// jet velocity, each with an optional start time and linear ramp), a pressure outlet (fixed pressure,
// zero normal gradient of velocity), or periodic (then the opposite side is periodic too). The velocity
// of an inflow face is the superficial one, U_s = eps u, directed into the domain. This file holds data
// and the two small rules on it (segment lookup, ramp); the solver applies them in flow/boundary_fill.
#pragma once

#include <array>
#include <vector>

#include "core/axis.hpp"
#include "core/vec3.hpp"

namespace freeboard::flow {

enum class Side : int { low = 0, high = 1 };
enum class BoundaryKind { wall, inflow, outlet, periodic };
enum class WallSlip { no_slip, free_slip };

// One piece of an inflow profile: faces whose centre lies in [from, to) along the two tangential axes
// (the normal component of from/to is ignored) blow at `superficial_velocity` [m/s] from `start_time`
// on. Later segments override earlier ones where they overlap, once started: before its start time a
// segment leaves the earlier ones in charge (the orifice blows with the distributor until the jet is
// switched on), and over `ramp_time` [s] it blends linearly from their velocity to its own.
struct InflowSegment {
  Vec3 from;
  Vec3 to;
  double superficial_velocity = 0.0;
  double start_time = 0.0;
  double ramp_time = 0.0;

  bool covers(const Vec3& point, int normal_axis) const;
  friend bool operator==(const InflowSegment&, const InflowSegment&) = default;
};

struct BoundaryCondition {
  BoundaryKind kind = BoundaryKind::wall;
  WallSlip slip = WallSlip::no_slip;
  Vec3 wall_velocity;                   // tangential velocity of a moving no-slip wall [m/s]
  double pressure = 101325.0;           // outlet pressure [Pa], held at the centre of the ghost cell beyond
                                        // the outlet face (the MFiX pressure-outlet convention)
  std::vector<InflowSegment> segments;  // inflow profile; faces no segment covers are closed

  // Superficial inflow velocity at `point` on the side (normal axis `normal_axis`) at `time`.
  double inflow_velocity(const Vec3& point, int normal_axis, double time) const;
  friend bool operator==(const BoundaryCondition&, const BoundaryCondition&) = default;
};

// The six sides, indexed by axis and side.
struct BoundarySet {
  std::array<std::array<BoundaryCondition, 2>, 3> sides;

  BoundaryCondition& at(Axis axis, Side side) { return sides[index(axis)][static_cast<int>(side)]; }
  const BoundaryCondition& at(Axis axis, Side side) const { return sides[index(axis)][static_cast<int>(side)]; }
  bool is_periodic(Axis axis) const { return at(axis, Side::low).kind == BoundaryKind::periodic; }
  bool has_outlet() const;
  friend bool operator==(const BoundarySet&, const BoundarySet&) = default;
};

// Throws CaseError when a periodic side faces a non-periodic one.
void check_boundaries(const BoundarySet& boundaries);

}  // namespace freeboard::flow
