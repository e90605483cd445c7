// Settling: bring a filled bed to rest under gravity, fast, for the start of a case or a benchmark.
//
// While settling, each particle feels an extra viscous force -c m v (background damping with rate c
// [1/s], as LIGGGHTS' fix viscous is used for packing): it removes the kinetic energy of the lattice
// collapse far faster than the 0.94 restitution alone would, and vanishes at rest, so the final packing
// is a mechanical equilibrium of the undamped model. Settling runs at least `minimum_time` (a bed
// filled at rest must first fall) and stops when the root-mean-square particle speed is below
// `speed_limit` (a few rattlers on the surface may still hop),
// or after `maximum_time`. Replaces any external forces of the solver.
#pragma once

#include "dem/dem_solver.hpp"

namespace freeboard::dem {

struct SettleReport {
  bool has_settled = false;
  double settle_time = 0.0;                  // simulated [s]
  double largest_speed = 0.0;                // at the end [m/s]
  double rms_speed = 0.0;                    // at the end [m/s]
  double kinetic_energy_per_particle = 0.0;  // at the end [J]
};

SettleReport settle_bed(DemSolver& solver, double minimum_time, double maximum_time, double speed_limit,
                        double damping_rate = 30.0);

}  // namespace freeboard::dem
