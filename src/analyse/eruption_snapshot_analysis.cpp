// eruption_snapshot_analysis: see eruption_snapshot_analysis.hpp.
#include "analyse/eruption_snapshot_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "analyse/eruption_monitor.hpp"
#include "analyse/eruption_table.hpp"
#include "analyse/snapshot_series.hpp"
#include "casefile/case_config.hpp"
#include "core/error.hpp"

namespace freeboard::analyse {

int analyse_eruptions(const EruptionAnalysisOptions& options) {
  const SnapshotSeries series =
      read_snapshot_series(options.run_directory, "analyse eruptions", SeriesSource::gas_frames_if_any);
  const std::vector<std::filesystem::path>& paths = series.paths;
  const std::string& case_text = series.case_text;
  const casefile::CaseConfig& config = series.config;

  diagnostics::EruptionSettings settings = config.eruptions.settings;
  if (options.void_threshold) {
    FREEBOARD_CHECK(*options.void_threshold > 0.0 && *options.void_threshold < 1.0, CaseError,
                    "analyse eruptions: --void-threshold = " << *options.void_threshold << ", must be in (0, 1)");
    settings.void_threshold = *options.void_threshold;
  }
  if (options.tracer_threshold) {
    FREEBOARD_CHECK(*options.tracer_threshold > 0.0 && *options.tracer_threshold <= 1.0, CaseError,
                    "analyse eruptions: --tracer-threshold = " << *options.tracer_threshold << ", must be in (0, 1]");
    settings.tracer_threshold = *options.tracer_threshold;
  }
  if (options.interstitial_minimum_fluidisation_velocity) {
    const double velocity = *options.interstitial_minimum_fluidisation_velocity;
    FREEBOARD_CHECK(std::isfinite(velocity) && velocity >= 0.0, CaseError,
                    "analyse eruptions: --interstitial-velocity = " << velocity << ", must be a velocity >= 0 in m/s");
    settings.interstitial_minimum_fluidisation_velocity = velocity;
  }
  EruptionMonitor monitor(settings, config.particles.diameter,
                          eruption_tracer(config, options.tracer, "analyse eruptions", options.run_directory));
  for (std::size_t k = 0; k < paths.size(); ++k) {
    monitor.add_frame(paths[k], !series.is_gas_frames);
    if (!options.quiet) std::fprintf(stderr, "\ranalyse eruptions: %zu of %zu frames", k + 1, paths.size());
  }
  if (!options.quiet) std::fprintf(stderr, "\n");

  const EruptionReport report = monitor.report();
  const auto out =
      options.output_directory.empty() ? options.run_directory / "from-snapshots" : options.output_directory;
  std::filesystem::create_directories(out);
  write_eruption_files(out, report, {case_text, paths.front().string(), 1, options.command_line});

  std::size_t n_surface_rate_eruptions = 0, n_surface_particle_eruptions = 0;
  for (const diagnostics::EruptionEvent& event : report.events) {
    if (event.apex_velocity_source == diagnostics::ApexVelocitySource::surface_rate) ++n_surface_rate_eruptions;
    if (event.apex_velocity_source == diagnostics::ApexVelocitySource::surface_particles)
      ++n_surface_particle_eruptions;
  }
  std::printf(
      "frames=%zu\nsource=%s\nframes_without_particle_velocity=%zu\ntracer=%s\nvoid_threshold=%.6g\n"
      "tracer_threshold=%.6g\nbubble_tracks=%zu\neruptions=%zu\neruptions_with_surface_rate_apex_velocity=%zu\n"
      "eruptions_with_surface_particles_apex_velocity=%zu\n",
      paths.size(), series.is_gas_frames ? "gas-frames" : "snapshots", monitor.n_frames_without_particle_velocity(),
      monitor.tracer().c_str(), settings.void_threshold, settings.tracer_threshold,
      monitor.analysis().tracker().tracks().size(), report.events.size(), n_surface_rate_eruptions,
      n_surface_particle_eruptions);
  std::printf("interstitial_minimum_fluidisation_velocity_m_per_s=%.6g\n",
              settings.interstitial_minimum_fluidisation_velocity);
  print_class_lines(report);  // and alpha over the eruptions that have one (u_i given, a track of enough frames)
  std::printf("output=%s\n", out.string().c_str());
  return 0;
}

}  // namespace freeboard::analyse
