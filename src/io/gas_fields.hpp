// Gas fields in a snapshot: the group /gas that sits next to /particles in particles_NNNNNN.h5.
//
// What a reader needs to see the gas: void fraction eps [-], pressure p [Pa] and density rho [kg/m^3]
// at cell centres; the interstitial velocity u [m/s] on its own faces (velocity_x on the x faces, ...);
// and, for plotting, the interstitial and superficial velocity at cell centres
// (flow/cell_centred_velocity.hpp), the superficial velocity U = eps u of the reference paper's Fig. 3-5. Shaped datasets are nz x ny x nx (x fastest),
// faces one longer along their own axis, cell vectors nz x ny x nx x 3; `cells`, `origin` and `spacing`
// describe the grid, so the XDMF index (io/xdmf_series.hpp) and analysis/ need nothing else.
//
// Reading back gives the grid and the stored fields (void fraction, pressure, density, face velocities)
// for diagnostics from saved snapshots (app/snapshot_analysis.hpp); analysis/freeboard_h5.py reads the
// same layout. Deliberately not here: ghost values and time-scheme history (the checkpoint keeps those,
// io/gas_checkpoint.hpp).
#pragma once

#include <cstdint>
#include <string>

#include "core/staggered_grid.hpp"
#include "flow/flow_state.hpp"
#include "io/hdf5_file.hpp"

namespace freeboard::io {

// Writes group /gas into an open file: the grid description, the fields above and the attribute time [s].
void write_gas_fields(const File& file, const StaggeredGrid& grid, const flow::FlowState& state);

// The gas of a snapshot: its grid and a flow state with the stored fields and time (ghosts, mass
// fluxes, the void density and the previous time levels are zero).
struct SnapshotGas {
  StaggeredGrid grid;
  flow::FlowState state;
};

// Reads group /gas of an open snapshot; throws IoError when it is missing or malformed.
SnapshotGas read_gas_fields(const File& file);

// The file name of the gas frame with the given output number: gas_frame_file_name(7) == "gas_000007.h5".
// A gas frame holds /run, /gas and the tracers of a snapshot, without /particles.
std::string gas_frame_file_name(std::int64_t output_index);

}  // namespace freeboard::io
