#include "analyse/snapshot_analysis.hpp"

#include <cstdio>
#include <sstream>
#include <vector>

#include "analyse/bubble_log.hpp"
#include "analyse/snapshot_series.hpp"
#include "casefile/case_config.hpp"
#include "core/error.hpp"
#include "diagnostics/bubble_frame.hpp"
#include "diagnostics/time_averages.hpp"
#include "io/atomic_file.hpp"
#include "io/average_fields.hpp"
#include "io/gas_fields.hpp"
#include "io/particle_snapshot.hpp"

namespace freeboard::analyse {

namespace {

// One row per track: id, frames, first and last time [s], mean equivalent diameter [m], rise velocity [m/s].
void write_track_table(std::ostream& out, const std::vector<diagnostics::BubbleTrack>& tracks) {
  out << "track,n_frames,first_time_s,last_time_s,mean_equivalent_diameter_m,rise_velocity_m_per_s\n";
  char line[256];
  for (const diagnostics::BubbleTrack& track : tracks) {
    double diameter = 0.0;
    for (const diagnostics::Bubble& state : track.states)
      diameter += state.equivalent_diameter / double(track.states.size());
    std::snprintf(line, sizeof(line), "%d,%zu,%.17g,%.17g,%.9g,%.9g\n", track.id, track.times.size(),
                  track.times.front(), track.times.back(), diameter, diagnostics::rise_velocity(track));
    out << line;
  }
}

}  // namespace

int analyse_snapshots(const AnalysisOptions& options) {
  const SnapshotSeries series = read_snapshot_series(options.run_directory, "analyse");
  const std::vector<std::filesystem::path>& paths = series.paths;
  const std::string& case_text = series.case_text;
  const casefile::CaseConfig& config = series.config;
  const double threshold = options.threshold.value_or(config.bubbles.threshold);
  const double averages_start = options.averages_start.value_or(config.averages.start_time);
  FREEBOARD_CHECK(threshold > 0.0 && threshold < 1.0, CaseError,
                  "analyse: --threshold = " << threshold << ", must be in (0, 1)");

  diagnostics::BubbleTracker tracker;
  std::ostringstream bubbles_log, surface_log;
  bubbles_log << io::csv_header(bubbles_log_columns);
  surface_log << io::csv_header(bed_surface_log_columns);
  std::optional<diagnostics::TimeAverages> averages;
  double previous_time = 0.0;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const io::File file = io::File::open_read_only(paths[k]);
    const io::SnapshotGas gas = io::read_gas_fields(file);
    if (!averages) averages.emplace(gas.grid, averages_start);
    const diagnostics::BubbleFrame frame =
        diagnostics::measure_bubble_frame(gas.state.time, gas.grid, gas.state.void_fraction, threshold, tracker);
    append_bubble_frame(bubbles_log, surface_log, frame);
    if (k > 0 && gas.state.time > averages_start) {
      const io::ParticleSnapshot particles = io::read_particle_snapshot(paths[k]);
      averages->add_sample(gas.state.time, gas.state.time - previous_time, gas.state, particles.particles);
    }
    previous_time = gas.state.time;
    if (!options.quiet) std::fprintf(stderr, "\ranalyse: %zu of %zu snapshots", k + 1, paths.size());
  }
  if (!options.quiet) std::fprintf(stderr, "\n");

  const auto out = options.run_directory / "from-snapshots";
  std::filesystem::create_directories(out);
  io::write_text_atomically(out / "bubbles.csv", [&](std::ostream& file) { file << bubbles_log.str(); });
  io::write_text_atomically(out / "bed_surface.csv", [&](std::ostream& file) { file << surface_log.str(); });
  io::write_text_atomically(out / "bubble_tracks.csv",
                            [&](std::ostream& file) { write_track_table(file, tracker.tracks()); });
  const io::RunProvenance provenance{case_text, paths.front().string(), 1, options.command_line};
  if (averages->has_samples()) io::write_average_file(out / "averages.h5", *averages, provenance);
  std::printf("snapshots=%zu\nthreshold=%.6g\nbubble_tracks=%zu\naverages_start_s=%.9g\naveraged_s=%.9g\noutput=%s\n",
              paths.size(), threshold, tracker.tracks().size(), averages_start, averages->sums().sampled_time,
              out.string().c_str());
  return 0;
}

}  // namespace freeboard::analyse
