// Boundary conditions written into the stored fields: ghost layers and fixed boundary-face velocities.
//
// Cell fields: a periodic ghost copies its image; at a pressure outlet the pressure ghost holds the
// outlet pressure (docs/model.md §15); everything else has zero normal gradient (the ghost copies its interior
// neighbour). Face fields of axis a: across their own axis the ghost beyond a boundary face copies it
// (zero gradient); across a tangential axis a no-slip wall or an inflow mirrors the value about the
// prescribed tangential velocity (u_ghost = 2 u_wall - u, so the wall value sits half-way), a free-slip
// wall or an outlet copies it. Normal velocities on wall faces are zero and on inflow faces U_s / eps_f,
// so that the face mass flux equals rho U_s A for the prescribed superficial velocity U_s.
// The momentum assembly reads the same rules through `tangential_closure`, so the two cannot disagree.
#pragma once

#include "core/grid_field.hpp"
#include "flow/boundary_conditions.hpp"

namespace freeboard::flow {

// How a tangential ghost of a velocity component relates to its interior neighbour.
struct TangentialClosure {
  bool is_dirichlet = false;  // true: mirror about `value`; false: zero gradient
  double value = 0.0;         // boundary value of the component [m/s]
};

// The closure of velocity component `component` at side (`across`, `side`), for a tangential axis.
TangentialClosure tangential_closure(const BoundarySet& boundaries, Axis component, Axis across, Side side);

// What a cell field holds in the ghosts beyond a pressure outlet.
enum class OutletGhost {
  zero_gradient,    // a copy of the interior neighbour (void fraction)
  outlet_pressure,  // the outlet's own pressure (pressure)
  zero,             // zero (the pressure correction: p' = 0 at a fixed pressure)
};

// Fills the ghost layer of a cell field: periodic images, the outlet rule at outlets, zero gradient
// elsewhere.
void fill_cell_ghosts(CellField& field, const BoundarySet& boundaries, OutletGhost at_outlets);

// Sets wall and inflow normal velocities at `time` [s] from the void fraction next to the face.
void apply_boundary_velocities(FaceVector& velocity, const CellField& void_fraction, const StaggeredGrid& grid,
                               const BoundarySet& boundaries, double time);

// Fills the ghosts of each velocity component (mirror or copy, as above).
void fill_velocity_ghosts(FaceVector& velocity, const BoundarySet& boundaries);

// Fills the ghosts of face mass fluxes: periodic images, zero gradient elsewhere.
void fill_flux_ghosts(FaceVector& mass_flux, const BoundarySet& boundaries);

}  // namespace freeboard::flow
