// Time averages on file: see average_fields.hpp.
#include "io/average_fields.hpp"

#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/grid_datasets.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/hdf5_dataset.hpp"

namespace freeboard::io {

namespace {

Annotation per_cell(const char* unit) { return {.unit = unit, .location = "cell"}; }

void write_sample_attributes(const Group& group, const diagnostics::TimeAverageSums& sums) {
  write_double_attribute(group, "start_time", sums.start_time);
  write_double_attribute(group, "sampled_time", sums.sampled_time);
  write_int64_attribute(group, "n_samples", std::int64_t(sums.n_samples));
  write_double_attribute(group, "first_sample_time", sums.first_sample_time);
  write_double_attribute(group, "last_sample_time", sums.last_sample_time);
}

}  // namespace

void write_average_file(const std::filesystem::path& path, const diagnostics::TimeAverages& averages,
                        const RunProvenance& provenance) {
  const StaggeredGrid& grid = averages.grid();
  const diagnostics::TimeAverageSums& sums = averages.sums();
  const diagnostics::TimeAverageFields means = averages.means();
  const FieldLayout cells(grid.n_cells);
  const std::vector<std::size_t> scalar_shape = interior_shape(cells), vector_shape = interior_shape(cells, true);
  write_hdf5_atomically(path, [&](const File& file) {
    write_run_provenance(file, provenance);
    const Group group = file.root().create_group("averages");
    write_sample_attributes(group, sums);
    write_grid_description(group, grid);
    write_shaped_dataset(group, "void_fraction", means.void_fraction, scalar_shape, per_cell("1"));
    write_shaped_dataset(group, "interstitial_velocity", means.interstitial_velocity, vector_shape, per_cell("m/s"));
    write_shaped_dataset(group, "superficial_velocity", means.superficial_velocity, vector_shape, per_cell("m/s"));
    write_shaped_dataset(group, "particle_velocity", means.particle_velocity, vector_shape, per_cell("m/s"));
  });
}

void write_average_checkpoint(const Group& checkpoint, const diagnostics::TimeAverageSums& sums) {
  const Group group = checkpoint.create_group("averages");
  write_sample_attributes(group, sums);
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
