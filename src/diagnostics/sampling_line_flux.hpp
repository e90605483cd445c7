// The upward tracer flux through the sampling line above the bed surface (docs/model.md §21, release profile).
//
// In each column i the line lies h_s cells above the local surface, y_m = y_s(x_i) + h_s dy, and
//   f_i = max(0, eps c rho_g (v - v_line))   [kg/(m^2 s)]
// with eps the void fraction, c the tracer mass fraction, rho_g the gas density and v the vertical
// interstitial velocity at the cell centre (flow/cell_centred_velocity.hpp); v_line is the line's
// velocity, dy_s/dt or the surface solids' velocity (eruption_analysis.hpp chooses), so v - v_line is
// the gas velocity relative to the moving line, and only upward flux counts. The products eps c rho v and
// eps c rho are interpolated linearly in y between the two cell centres around y_m (held at the
// top or bottom row beyond the centres) and averaged over z in 3D. Measuring h_s cells above the
// surface keeps the surface definition's noise out of the flux. Deliberately not here: the time
// integral and the mapping to xi (eruption_analysis.hpp).
#pragma once

#include <vector>

#include "core/grid_field.hpp"
#include "flow/flow_state.hpp"

namespace freeboard::diagnostics {

// f_i of every column (nx values) [kg/(m^2 s)]; `surface_heights` y_s [m] and `surface_velocities`
// v_line [m/s] per column, `sampling_height` h_s in cells.
std::vector<double> upward_tracer_flux(const StaggeredGrid& grid, const flow::FlowState& gas, const CellField& tracer,
                                       const std::vector<double>& surface_heights,
                                       const std::vector<double>& surface_velocities, int sampling_height);

}  // namespace freeboard::diagnostics
