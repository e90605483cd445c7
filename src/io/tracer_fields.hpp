// Tracer fields in a snapshot: each tracer's mass fraction beside the gas fields in /gas.
//
// /gas/tracer_names lists the tracers (string array, case order) and /gas/tracer_<name> holds the mass
// fraction c [-] of each at cell centres, nz x ny x nx like the other cell fields (io/gas_fields.hpp),
// so that the XDMF index shows them on the gas grid and analysis/ draws PLIF-like pictures from them.
// Deliberately not here: the carrier density and the budget (the checkpoint holds those,
// io/tracer_checkpoint.hpp).
#pragma once

#include "io/hdf5_file.hpp"
#include "scalar/tracer_transport.hpp"

namespace freeboard::io {

// Writes the datasets into the existing group /gas of an open file (write_gas_fields first).
void write_tracer_fields(const File& file, const scalar::TracerTransport& tracers);

}  // namespace freeboard::io
