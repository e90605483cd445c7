// Time averages on file: see average_fields.hpp.
#include "io/average_fields.hpp"

#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"

namespace freeboard::io {

namespace {

Annotation per_cell(const char* unit) { return {.unit = unit, .location = "cell"}; }

}  // namespace

void write_average_file(const std::filesystem::path& path, const diagnostics::TimeAverages& averages,
                        const RunProvenance& provenance) {
  const StaggeredGrid& grid = averages.grid();
  const diagnostics::TimeAverageSums& sums = averages.sums();
  const diagnostics::TimeAverageFields means = averages.means();
  const std::vector<std::size_t> scalar_shape = {std::size_t(grid.n_cells[2]), std::size_t(grid.n_cells[1]),
                                                 std::size_t(grid.n_cells[0])};
  const std::vector<std::size_t> vector_shape = {scalar_shape[0], scalar_shape[1], scalar_shape[2], 3};
  write_hdf5_atomically(path, [&](const File& file) {
    write_run_provenance(file, provenance);
    const Group group = file.root().create_group("averages");
    write_double_attribute(group, "start_time", sums.start_time);
    write_double_attribute(group, "sampled_time", sums.sampled_time);
    write_int64_attribute(group, "n_samples", std::int64_t(sums.n_samples));
    write_double_attribute(group, "first_sample_time", sums.first_sample_time);
    write_double_attribute(group, "last_sample_time", sums.last_sample_time);
    const std::vector<std::int64_t> cells = {grid.n_cells[0], grid.n_cells[1], grid.n_cells[2]};
    const std::vector<double> origin = {grid.origin[0], grid.origin[1], grid.origin[2]};
    const std::vector<double> spacing = {grid.spacing[0], grid.spacing[1], grid.spacing[2]};
    write_dataset(group, "cells", cells, {.unit = "1", .location = "global"});
    write_dataset(group, "origin", origin, {.unit = "m", .location = "global"});
    write_dataset(group, "spacing", spacing, {.unit = "m", .location = "global"});
    write_shaped_dataset(group, "void_fraction", means.void_fraction, scalar_shape, per_cell("1"));
    write_shaped_dataset(group, "interstitial_velocity", means.interstitial_velocity, vector_shape, per_cell("m/s"));
    write_shaped_dataset(group, "superficial_velocity", means.superficial_velocity, vector_shape, per_cell("m/s"));
    write_shaped_dataset(group, "particle_velocity", means.particle_velocity, vector_shape, per_cell("m/s"));
  });
}

void write_average_checkpoint(const Group& checkpoint, const diagnostics::TimeAverageSums& sums) {
  const Group group = checkpoint.create_group("averages");
  write_double_attribute(group, "start_time", sums.start_time);
  write_double_attribute(group, "sampled_time", sums.sampled_time);
  write_int64_attribute(group, "n_samples", std::int64_t(sums.n_samples));
  write_double_attribute(group, "first_sample_time", sums.first_sample_time);
  write_double_attribute(group, "last_sample_time", sums.last_sample_time);
  write_dataset(group, "void_fraction_dt", sums.void_fraction, per_cell("s"));
  write_dataset(group, "interstitial_velocity_dt", sums.interstitial_velocity, per_cell("m"));
  write_dataset(group, "superficial_velocity_dt", sums.superficial_velocity, per_cell("m"));
  write_dataset(group, "particle_momentum_dt", sums.particle_momentum, per_cell("m^4"));
  write_dataset(group, "particle_volume_dt", sums.particle_volume, per_cell("m^3 s"));
}

diagnostics::TimeAverageSums read_average_checkpoint(const Group& checkpoint) {
  FREEBOARD_CHECK(checkpoint.has("averages"), IoError,
                  "HDF5 " << checkpoint.describe("averages") << " does not exist, but the case averages");
  const Group group = checkpoint.open_group("averages");
  diagnostics::TimeAverageSums sums;
  sums.start_time = read_double_attribute(group, "start_time");
  sums.sampled_time = read_double_attribute(group, "sampled_time");
  sums.n_samples = long(read_int64_attribute(group, "n_samples"));
  sums.first_sample_time = read_double_attribute(group, "first_sample_time");
  sums.last_sample_time = read_double_attribute(group, "last_sample_time");
  sums.void_fraction = read_double_dataset(group, "void_fraction_dt");
  sums.interstitial_velocity = read_double_dataset(group, "interstitial_velocity_dt");
  sums.superficial_velocity = read_double_dataset(group, "superficial_velocity_dt");
  sums.particle_momentum = read_double_dataset(group, "particle_momentum_dt");
  sums.particle_volume = read_double_dataset(group, "particle_volume_dt");
  return sums;
}

}  // namespace freeboard::io
