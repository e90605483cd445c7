// Time averages on file: the means in averages.h5 for analysis, the running sums in checkpoints.
//
// averages.h5 holds /run and /averages: attributes start_time, sampled_time [s], n_samples,
// first_sample_time, last_sample_time [s]; cells, origin, spacing like /gas (io/gas_fields.hpp); and the
// means void_fraction (nz x ny x nx), interstitial_velocity, superficial_velocity and particle_velocity
// (nz x ny x nx x 3, NaN where no particle ever was), location "cell". It is rewritten atomically at
// every snapshot, so it always holds the averages up to the latest one. /checkpoint/averages holds
// diagnostics::TimeAverageSums as they are (rank-1 arrays), so a resumed run averages on bit for bit.
// The layout is in src/io/README.md.
#pragma once

#include <filesystem>

#include "diagnostics/time_averages.hpp"
#include "io/hdf5_file.hpp"
#include "io/provenance.hpp"

namespace freeboard::io {

void write_average_file(const std::filesystem::path& path, const diagnostics::TimeAverages& averages,
                        const RunProvenance& provenance);

void write_average_checkpoint(const Group& checkpoint, const diagnostics::TimeAverageSums& sums);

// Throws IoError when /checkpoint/averages is missing or malformed.
diagnostics::TimeAverageSums read_average_checkpoint(const Group& checkpoint);

}  // namespace freeboard::io
