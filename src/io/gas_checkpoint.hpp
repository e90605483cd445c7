// Gas checkpoints: the complete state of the gas solver, stored so that a restart continues bit for bit.
//
// Every field of flow::FlowState is stored whole, ghost layers included, as the rank-1 array it is in
// memory: pressure, density, void fraction and eps rho at cell centres, the velocity and mass flux on
// the faces of each axis, and the eps rho and velocity of the two previous time levels that backward
// Euler and BDF2 read, with the time and the number of completed flow steps. Doubles round-trip bit
// for bit. The group is /checkpoint/gas of the checkpoint file, beside the particle state
// (io/dem_checkpoint.hpp); the layout is in src/io/README.md.
//
// Deliberately not here: the linear solvers' factorisations (rebuilt within every step), the
// interphase terms (recomputed from the particles before they are used), the grid and the boundary
// conditions (they come from the case, which src/app checks against the checkpoint's /run/case_text).
#pragma once

#include "core/staggered_grid.hpp"
#include "flow/flow_state.hpp"
#include "io/hdf5_file.hpp"

namespace freeboard::io {

// Writes group `gas` below `checkpoint`.
void write_gas_checkpoint(const Group& checkpoint, const flow::FlowState& state);

// Reads group `gas` below `checkpoint` into a state laid out on `grid`; throws IoError when a field is
// missing or its size does not match the grid.
flow::FlowState read_gas_checkpoint(const Group& checkpoint, const StaggeredGrid& grid);

}  // namespace freeboard::io
