// Bubble tracks in checkpoints: see bubble_checkpoint.hpp.
#include "io/bubble_checkpoint.hpp"

#include "core/error.hpp"
#include "io/hdf5_dataset.hpp"

namespace freeboard::io {

namespace {

Annotation per_row(const char* unit) { return {.unit = unit, .location = "bubble_frame"}; }

}  // namespace

void write_bubble_checkpoint(const Group& checkpoint, const std::vector<diagnostics::BubbleTrack>& tracks) {
  const Group group = checkpoint.create_group("bubbles");
  std::vector<std::int64_t> track_of_row, n_cells, is_open;
  std::vector<double> time, area, diameter, lowest, highest;
  std::vector<Vec3> centroid;
  for (const diagnostics::BubbleTrack& track : tracks) {
    is_open.push_back(track.is_open ? 1 : 0);
    for (std::size_t k = 0; k < track.times.size(); ++k) {
      const diagnostics::Bubble& bubble = track.states[k];
      track_of_row.push_back(track.id);
      time.push_back(track.times[k]);
      n_cells.push_back(bubble.n_cells);
      area.push_back(bubble.area);
      diameter.push_back(bubble.equivalent_diameter);
      centroid.push_back(bubble.centroid);
      lowest.push_back(bubble.lowest);
      highest.push_back(bubble.highest);
    }
  }
  write_dataset(group, "is_open", is_open, {.unit = "1", .location = "bubble_track"});
  write_dataset(group, "track", track_of_row, per_row("1"));
  write_dataset(group, "time", time, per_row("s"));
  write_dataset(group, "n_cells", n_cells, per_row("1"));
  write_dataset(group, "area", area, per_row("m^2"));
  write_dataset(group, "equivalent_diameter", diameter, per_row("m"));
  write_dataset(group, "centroid", centroid, per_row("m"));
  write_dataset(group, "lowest", lowest, per_row("m"));
  write_dataset(group, "highest", highest, per_row("m"));
}

std::vector<diagnostics::BubbleTrack> read_bubble_checkpoint(const Group& checkpoint) {
  FREEBOARD_CHECK(checkpoint.has("bubbles"), IoError,
                  "HDF5 " << checkpoint.describe("bubbles") << " does not exist, but the case tracks bubbles");
  const Group group = checkpoint.open_group("bubbles");
  const std::vector<std::int64_t> is_open = read_int64_dataset(group, "is_open");
  const std::vector<std::int64_t> track_of_row = read_int64_dataset(group, "track");
  const std::vector<double> time = read_double_dataset(group, "time");
  const std::vector<std::int64_t> n_cells = read_int64_dataset(group, "n_cells");
  const std::vector<double> area = read_double_dataset(group, "area");
  const std::vector<double> diameter = read_double_dataset(group, "equivalent_diameter");
  const std::vector<Vec3> centroid = read_vec3_dataset(group, "centroid");
  const std::vector<double> lowest = read_double_dataset(group, "lowest");
  const std::vector<double> highest = read_double_dataset(group, "highest");
  const std::size_t rows = track_of_row.size();
  FREEBOARD_CHECK(time.size() == rows && n_cells.size() == rows && area.size() == rows && diameter.size() == rows &&
                      centroid.size() == rows && lowest.size() == rows && highest.size() == rows,
                  IoError, "HDF5 " << group.describe() << " has bubble rows of different lengths");
  std::vector<diagnostics::BubbleTrack> tracks(is_open.size());
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    tracks[t].id = int(t);
    tracks[t].is_open = is_open[t] != 0;
  }
  for (std::size_t k = 0; k < rows; ++k) {
    FREEBOARD_CHECK(track_of_row[k] >= 0 && std::size_t(track_of_row[k]) < tracks.size(), IoError,
                    "HDF5 " << group.describe("track") << " row " << k << " names track " << track_of_row[k] << " of "
                            << tracks.size());
    diagnostics::BubbleTrack& track = tracks[std::size_t(track_of_row[k])];
    track.times.push_back(time[k]);
    track.states.push_back({int(n_cells[k]), area[k], diameter[k], centroid[k], lowest[k], highest[k]});
  }
  return tracks;
}

}  // namespace freeboard::io
