// snapshot_series: see snapshot_series.hpp.
#include "analyse/snapshot_series.hpp"

#include <algorithm>
#include <optional>

#include "core/error.hpp"
#include "io/gas_fields.hpp"
#include "io/hdf5_dataset.hpp"
#include "io/hdf5_file.hpp"
#include "io/particle_snapshot.hpp"

namespace freeboard::analyse {

namespace {

// The lowest k for which the directory holds the file name_of(k): 0 for a run's own series, more for a
// run resumed from a compact checkpoint, whose earlier files stayed with the original run
// (io/compact_checkpoint.hpp). Empty when there is none.
std::optional<std::int64_t> lowest_number(const std::filesystem::path& run_directory,
                                          std::string (*name_of)(std::int64_t)) {
  std::optional<std::int64_t> lowest;
  if (!std::filesystem::is_directory(run_directory)) return lowest;
  constexpr const char* digits = "0123456789";
  for (const auto& entry : std::filesystem::directory_iterator(run_directory)) {
    const std::string name = entry.path().filename().string();
    const std::size_t begin = name.find_first_of(digits);
    if (begin == std::string::npos) continue;
    const std::size_t end = std::min(name.find_first_not_of(digits, begin), begin + 12);
    const std::int64_t k = std::stoll(name.substr(begin, end - begin));
    if (name_of(k) == name && (!lowest || k < *lowest)) lowest = k;
  }
  return lowest;
}

}  // namespace

SnapshotSeries read_snapshot_series(const std::filesystem::path& run_directory, const std::string& command,
                                    SeriesSource source) {
  SnapshotSeries series;
  const std::optional<std::int64_t> first_gas_frame = lowest_number(run_directory, io::gas_frame_file_name);
  const bool gas_frames = source == SeriesSource::gas_frames_if_any && first_gas_frame.has_value();
  series.is_gas_frames = gas_frames;
  const std::int64_t first_number =
      gas_frames ? *first_gas_frame : lowest_number(run_directory, io::particle_snapshot_file_name).value_or(0);
  for (std::int64_t k = first_number;; ++k) {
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

}  // namespace freeboard::analyse
