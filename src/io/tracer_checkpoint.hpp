// Tracer checkpoints: the whole state of the passive tracers in /checkpoint/tracers, bit for bit.
//
// Holds the tracer names (string array, case order), the carrier density m [kg/m^3] and each tracer's
// mass fraction c [-] (datasets carrier_density and mass_fraction_<name>, one value per interior cell
// in x-fastest order), the cumulative injected and outflow tracer masses [kg] per tracer, and the
// attributes time [s] and n_steps: scalar::TracerCheckpoint, with which TracerTransport continues bit
// for bit. The layout is in src/io/README.md.
#pragma once

#include <string>
#include <vector>

#include "io/hdf5_file.hpp"
#include "scalar/tracer_checkpoint.hpp"

namespace freeboard::io {

void write_tracer_checkpoint(const Group& checkpoint, const std::vector<std::string>& names,
                             const scalar::TracerCheckpoint& state);

// Reads /checkpoint/tracers; throws IoError when it is missing, malformed, or lists other tracers
// than `names` (a checkpoint belongs to its case).
scalar::TracerCheckpoint read_tracer_checkpoint(const Group& checkpoint, const std::vector<std::string>& names);

}  // namespace freeboard::io
