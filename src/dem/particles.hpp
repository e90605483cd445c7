// Particles: the DEM state as a structure of arrays with stable ids.
//
// One array per property, all of the same length, indexed by the particle's current slot. Slots change
// when the particles are re-sorted by cell for cache locality (`permute`), ids never do: outputs,
// checkpoints and contact histories refer to particles by id. The Adams-Bashforth histories live here
// too because they belong to the particle and move with it on a re-sort.
//
// Units: position [m], velocity [m/s], angular_velocity [rad/s], force [N], torque [N m], radius [m],
// mass [kg]. Moment of inertia of a solid sphere, I = (2/5) m R^2, is derived, not stored.
//
// Frozen particles (fixed beds, targets) keep their position and zero velocity: the integrators skip
// them, while they still take part in contacts (as partners of infinite mass, m_eff = m of the other
// particle), in the void fraction and in the drag, whose reaction the gas feels. `frozen` is empty
// when no particle is frozen (the common case costs nothing), else one flag per slot.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace freeboard::dem {

using ParticleId = std::uint32_t;

// Previous right-hand sides of the three integrated equations, newest first ([0] = step n-1).
struct MultistepHistory {
  std::vector<Vec3> velocity[2];              // dx/dt at n-1, n-2 [m/s]
  std::vector<Vec3> acceleration[2];          // dv/dt at n-1, n-2 [m/s^2]
  std::vector<Vec3> angular_acceleration[2];  // dω/dt at n-1, n-2 [rad/s^2]
};

// A force of the form F = c (u - v) + F0 on each particle, set from outside the DEM (the gas coupling:
// c = V_p beta / (1 - eps) [kg/s], u the interpolated gas velocity [m/s], F0 = -V_p grad p [N]) and held
// while the DEM sub-steps run, with v the particle's own current velocity. Empty when nothing sets it.
struct LinearForcing {
  std::vector<double> coefficient;  // c [kg/s]
  std::vector<Vec3> velocity;       // u [m/s]
  std::vector<Vec3> force;          // F0 [N]
};

// The parts of each particle's force at the last force evaluation of the last step, per slot [N]:
// drag c (u - v) and pressure-gradient force F0 of the gas forcing (zero without it), the contact force
// (the total less those two and the external forces, so it carries the round-off of that difference)
// and the walls' share of the contact force. Recorded only when asked for
// (DemSolver::record_force_parts); per slot like the arrays below, but not permuted with them: each
// evaluation rewrites them.
struct ForceParts {
  std::vector<Vec3> drag, pressure_gradient, contact, wall;
};

struct Particles {
  std::vector<ParticleId> id;
  std::vector<std::uint16_t> species;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angular_velocity;
  std::vector<Vec3> force;           // total force of the current step, reset before every force evaluation
  std::vector<Vec3> torque;          // total torque of the current step
  std::vector<std::uint8_t> frozen;  // 1: held fixed; empty when none is
  MultistepHistory history;
  LinearForcing forcing;
  // Number of valid history levels (0, 1 or 2) of the whole system: the Adams-Bashforth starter reads it.
  int n_history_levels = 0;

  std::size_t size() const { return id.size(); }

  bool is_frozen(std::size_t slot) const { return !frozen.empty() && frozen[slot] != 0; }
  bool has_frozen() const { return !frozen.empty(); }

  // Holds the particle in `slot` fixed from now on; its velocity and spin become zero.
  void freeze(std::size_t slot);

  // Appends one particle at rest; returns its slot.
  std::size_t add(ParticleId particle_id, std::uint16_t particle_species, double particle_radius, double particle_mass,
                  const Vec3& particle_position);

  // Reorders every per-particle array so that new slot k holds old slot order[k].
  void permute(std::span<const std::uint32_t> order);

  // Allocates the multistep history arrays (zero) for the current particle count.
  void allocate_history();
};

// Mass of a sphere of the given radius [m] and density [kg/m^3].
double sphere_mass(double radius, double density);

}  // namespace freeboard::dem
