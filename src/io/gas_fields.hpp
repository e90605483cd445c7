// Gas fields in a snapshot: the group /gas that sits next to /particles in particles_NNNNNN.h5.
//
// What a reader needs to see the gas: void fraction eps [-], pressure p [Pa] and density rho [kg/m^3]
// at cell centres; the interstitial velocity u [m/s] on its own faces (velocity_x on the x faces, ...);
// and, for plotting, the interstitial and superficial velocity at cell centres
// (flow/cell_centred_velocity.hpp), the superficial velocity U = eps u of the reference paper's Fig. 3-5. Shaped datasets are nz x ny x nx (x fastest),
// faces one longer along their own axis, cell vectors nz x ny x nx x 3; `cells`, `origin` and `spacing`
// describe the grid, so the XDMF index (io/xdmf_series.hpp) and analysis/ need nothing else.
//
// A gas frame adds the cell particle velocity `particle_velocity` (nz x ny x nx x 3, m/s, NaN in cells
// without a particle centre; diagnostics/particle_cell_velocity.hpp), which the eruption analysis takes
// the dome's motion from; a particle snapshot carries the particles themselves instead.
//
// Reading back gives the grid and the stored fields (void fraction, pressure, density, face velocities
// and, when the file has it, the particle velocity: gas frames written before it was stored have not)
// for diagnostics from saved snapshots (analyse/snapshot_analysis.hpp); analysis/freeboard_h5.py reads the
// same layout. Deliberately not here: ghost values and time-scheme history (the checkpoint keeps those,
// io/gas_checkpoint.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/staggered_grid.hpp"
#include "flow/flow_state.hpp"
#include "io/hdf5_file.hpp"

namespace freeboard::io {

// Writes group /gas into an open file: the grid description, the fields above and the attribute time [s].
void write_gas_fields(const File& file, const StaggeredGrid& grid, const flow::FlowState& state);

// Adds /gas/particle_velocity to a group written by write_gas_fields: `particle_velocity` 3 per interior
// cell of `grid` in x-fastest order [m/s], NaN where no particle lies.
void write_particle_velocity(const File& file, const StaggeredGrid& grid, const std::vector<double>& particle_velocity);

// The gas of a snapshot: its grid and a flow state with the stored fields and time (ghosts, mass
// fluxes, the void density and the previous time levels are zero).
struct SnapshotGas {
  StaggeredGrid grid;
  flow::FlowState state;
  std::vector<double> particle_velocity;  // 3 per cell [m/s]; empty when the file has none
};

// Reads group /gas of an open snapshot or gas frame; throws IoError when it is missing or malformed
// (a particle velocity of the wrong shape included; a missing one is not an error).
SnapshotGas read_gas_fields(const File& file);

// The file name of the gas frame with the given output number: gas_frame_file_name(7) == "gas_000007.h5".
// A gas frame holds /run, /gas and the tracers of a snapshot, without /particles.
std::string gas_frame_file_name(std::int64_t output_index);

}  // namespace freeboard::io
