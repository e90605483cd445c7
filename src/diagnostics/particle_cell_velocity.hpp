// Particle (solids) velocity per gas cell: the solids-volume-weighted mean velocity of the particles
// whose centres lie in a cell,
//   v_p(cell) = sum_i V_i v_i / sum_i V_i   [m/s],   V_i = 4/3 pi r_i^3 [m^3],
// NaN where no particle centre lies. Each particle counts whole in the one cell holding its centre
// (clamped to the grid), not spread by the coupling kernel: the quantity is "how the solids in this
// cell move", which needs no smoothing, and a particle is a third of a cell across in the reference bed.
// The deposition is written once and serves both the instantaneous field of a gas frame
// (run/case_run.cpp, io/gas_fields.hpp) or of a particle snapshot (analyse/eruption_snapshot_analysis.cpp)
// and the time averages (time_averages.hpp), which add it up with the step length as the weight.
// Deliberately not here: the void fraction (coupling/, kernel-weighted) and any file.
#pragma once

#include <vector>

#include "core/staggered_grid.hpp"
#include "dem/particles.hpp"

namespace freeboard::diagnostics {

// Adds weight x V_i to volume[k] and weight x V_i v_i to momentum[3 k + a] for every particle, k the
// interior cell (x-fastest) holding its centre; in slot order, so that the sums are bitwise
// reproducible for a given particle order. `volume` has one entry per interior cell, `momentum` three.
// With weight = dt [s] the sums are [m^3 s] and [m^4].
void deposit_particle_momentum(const StaggeredGrid& grid, const dem::Particles& particles, double weight,
                               std::vector<double>& volume, std::vector<double>& momentum);

// momentum / volume per cell and axis (3 per cell) [m/s]; NaN where volume is not positive.
std::vector<double> mean_particle_velocity(const std::vector<double>& volume, const std::vector<double>& momentum);

// The instantaneous particle velocity of every interior cell of `grid` (3 per cell, x-fastest) [m/s],
// NaN in cells without a particle centre.
std::vector<double> cell_particle_velocity(const StaggeredGrid& grid, const dem::Particles& particles);

}  // namespace freeboard::diagnostics
