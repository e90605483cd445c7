// snapshot_series: see snapshot_series.hpp.
#include "app/snapshot_series.hpp"

#include "core/error.hpp"
#include "io/gas_fields.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/hdf5_file.hpp"
#include "io/particle_snapshot.hpp"

namespace freeboard::app {

SnapshotSeries read_snapshot_series(const std::filesystem::path& run_directory, const std::string& command,
                                    SeriesSource source) {
  SnapshotSeries series;
  const bool gas_frames =
      source == SeriesSource::gas_frames_if_any && std::filesystem::exists(run_directory / io::gas_frame_file_name(0));
  series.is_gas_frames = gas_frames;
  for (std::int64_t k = 0;; ++k) {
    const auto path = run_directory / (gas_frames ? io::gas_frame_file_name(k) : io::particle_snapshot_file_name(k));
    if (!std::filesystem::exists(path)) break;
    series.paths.push_back(path);
  }
  FREEBOARD_CHECK(!series.paths.empty(), CaseError,
                  command << ": no snapshot '" << (run_directory / io::particle_snapshot_file_name(0)).string()
                          << "' (a run writes them every output.snapshot_interval)");
  const io::File first = io::File::open_read_only(series.paths.front());
  series.case_text = io::read_string_dataset(first.root().open_group("run"), "case_text");
  series.config = casefile::read_case_text(series.case_text, series.paths.front().string() + ":/run/case_text");
  FREEBOARD_CHECK(series.config.run.model == casefile::Model::cfd_dem, CaseError,
                  command << ": the run in '" << run_directory.string()
                          << "' is particle-only (run.model = \"dem\"): its snapshots hold no gas");
  return series;
}

}  // namespace freeboard::app
