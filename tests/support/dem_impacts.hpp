// Head-on impacts for DEM tests: one particle against the bottom wall or two particles along x, run
// until the contact has ended, with the rebound measured as the restitution and the contact duration.
//
// The contact start and end are located between steps by linear interpolation of the gap, which is
// accurate to O(h²) because the gap is smooth there.
#pragma once

#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>

#include "dem/dem_solver.hpp"

namespace freeboard::testing {

// One thread while it lives: with one or two particles OpenMP's fork and join at every step would
// cost more than the step itself.
class SingleThread {
 public:
  SingleThread() : m_threads_before(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~SingleThread() { omp_set_num_threads(m_threads_before); }
  SingleThread(const SingleThread&) = delete;
  SingleThread& operator=(const SingleThread&) = delete;

 private:
  int m_threads_before;
};

struct ImpactResult {
  double restitution;  // rebound over approach speed [-]
  double duration;     // [s]
  Vec3 velocity_after;
  Vec3 angular_velocity_after;
};

// Gap between the particle surfaces (pair) or particle and bottom wall (single particle) [m].
inline double impact_gap(const dem::Particles& p) {
  if (p.size() == 2) return norm(p.position[1] - p.position[0]) - p.radius[0] - p.radius[1];
  return p.position[0][1] - p.radius[0];
}

// Speed at which the gap closes [m/s].
inline double approach_speed(const dem::Particles& p) {
  if (p.size() == 2) {
    const Vec3 n = (1.0 / norm(p.position[1] - p.position[0])) * (p.position[1] - p.position[0]);
    return dot(p.velocity[0] - p.velocity[1], n);
  }
  return -p.velocity[0][1];
}

// Steps the solver through one contact and 20 steps beyond it.
inline ImpactResult run_impact(dem::DemSolver& solver) {
  const double speed_before = approach_speed(solver.particles());
  const double h = solver.settings().time_step;
  double start = -1.0, end = -1.0;
  double previous_gap = impact_gap(solver.particles());
  for (int step = 0; step < 200000 && end < 0.0; ++step) {
    const double t = solver.time();
    solver.step();
    const double current_gap = impact_gap(solver.particles());
    if (start < 0.0 && previous_gap > 0.0 && current_gap <= 0.0)
      start = t + h * previous_gap / (previous_gap - current_gap);
    if (start >= 0.0 && previous_gap <= 0.0 && current_gap > 0.0)
      end = t + h * previous_gap / (previous_gap - current_gap);
    previous_gap = current_gap;
  }
  REQUIRE(end > 0.0);
  for (int step = 0; step < 20; ++step) solver.step();  // leave the contact well behind
  const dem::Particles& p = solver.particles();
  return {-approach_speed(p) / speed_before, end - start, p.velocity[0], p.angular_velocity[0]};
}

}  // namespace freeboard::testing
