// The dome shell's particle velocity: how the solids over an erupting bubble move, the apex velocity of
// the release features (docs/model.md §21, features: positive while the dome lifts or ruptures upward,
// negative while it collapses, particles raining back).
//
// The shell is made of the cells of the dome's central columns, |x_i - x_0| <= central_band x w (0.33, the
// band of F_c; the apex column always), whose centres lie above the bubble roof y_r(x_i) of the last
// frame in which the bubble was closed, and whose solids fraction 1 - eps exceeds surface_solids_fraction
// (0.1, the bed surface's threshold: what is sparser is freeboard, not shell). Its velocity is the
// solids-volume-weighted mean of the cell particle velocity (particle_cell_velocity.hpp),
//   v_shell = sum (1 - eps) v_p,y / sum (1 - eps)   [m/s]   over the shell's cells (equal cell volumes),
// cells without a particle centre left out; NaN when the shell holds no solids (the dome dispersed).
// Then the apex velocity is that of the surface's solids in the shell's columns (below), solids-volume
// weighted: what the surface over the apex is made of once the dome has gone, the particles raining
// back or the bubble floor. On the 5.64 m/s run the shell was empty at peak release for 3 of the 4
// eruptions whose frames had particle velocities (30-70 ms after t_e), so without this rule the
// collapse test of P5 could not be made for most eruptions.
// Why the central band and not the apex column with its two neighbours: at rupture the apex column is the
// opening and holds no solids, so one needs columns beside it; a fixed number of columns would be a
// share of the dome that changes with the grid, while the band scales with w (3 columns for a 10-cell
// dome, 13 for a 40-cell one); and beyond it the flanks slide sideways and down off even a lifting dome,
// which would pull the apex's motion down. Why the particle velocity and not dy_s/dt at the apex: when the
// bubble breaks through, the surface over it drops from the dome top to the bubble floor within a frame
// (dy_s/dt of -23 m/s at the first eruption of the 5.64 m/s run), a collapse that no particle makes.
// The same solids give the velocity of the bed surface's material in each column: the solids-volume-
// weighted vertical particle velocity of the column's highest cell with solids above the threshold at or
// below y_s + dy/2 (the cell the surface lies in). The sampling line of the release flux moves with it
// (sampling_line_flux.hpp) instead of with dy_s/dt, which at a rupture is the surface jumping down to the
// bubble floor: a line "moving" at -3.6 m/s through tracer-laden gas counts that gas as released.
// In 3D the columns are x-columns with the cells of every z, the solids fraction averaged over z as for
// the surface (bubbles.hpp). Deliberately not here: which frame is asked (eruption_analysis.hpp).
#pragma once

#include <vector>

#include "core/grid_field.hpp"
#include "diagnostics/dome.hpp"

namespace freeboard::diagnostics {

// The solids of one frame that a shell can hold, per column i and row j (entry i + nx j), the cells of
// every z summed, cells with a particle velocity only, and rows whose z-mean solids fraction does not
// exceed the threshold left at zero.
struct SolidsColumns {
  int n_columns = 0, n_rows = 0;
  std::vector<double> solids;             // sum over z of 1 - eps [-]
  std::vector<double> vertical_momentum;  // sum over z of (1 - eps) v_p,y [m/s]
};

// `void_fraction` at cell centres of `grid`; `particle_velocity` 3 per interior cell (x-fastest) [m/s],
// NaN where no particle lies; `solids_threshold` the surface_solids_fraction [-].
SolidsColumns solids_columns(const StaggeredGrid& grid, const CellField& void_fraction,
                             const std::vector<double>& particle_velocity, double solids_threshold);

// The columns a shell is made of and the roof under each.
struct DomeShell {
  std::vector<int> columns;          // i, increasing
  std::vector<double> roof_heights;  // y_r of each column in the last closed frame [m]
};

// The central columns of `dome` (the dome of the last closed frame): centres within central_band x w of
// x_0 among the dome's columns, and the apex column whatever w.
DomeShell dome_shell(const StaggeredGrid& grid, const Dome& dome, double central_band);

// v_shell of `shell` in the frame of `solids` [m/s]; NaN when its cells hold no solids.
double shell_vertical_velocity(const StaggeredGrid& grid, const SolidsColumns& solids, const DomeShell& shell);

// The solids-volume-weighted vertical velocity of the surface cells (see above) of the shell's columns
// [m/s], for `surface_heights` y_s [m]: the apex velocity once the shell has dispersed. NaN when none of
// those columns has a surface cell with solids.
double shell_surface_velocity(const StaggeredGrid& grid, const SolidsColumns& solids, const DomeShell& shell,
                              const std::vector<double>& surface_heights);

// The vertical velocity of the surface's solids per column (nx values) [m/s], for `surface_heights` y_s
// [m]; NaN where the column has no cell with solids and a particle velocity at or below y_s + dy/2.
std::vector<double> surface_solids_velocities(const StaggeredGrid& grid, const SolidsColumns& solids,
                                              const std::vector<double>& surface_heights);

}  // namespace freeboard::diagnostics
