// eruption_snapshot_analysis: see eruption_snapshot_analysis.hpp.
#include "app/eruption_snapshot_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "app/eruption_table.hpp"
#include "app/snapshot_series.hpp"
#include "casefile/case_config.hpp"
#include "core/error.hpp"
#include "diagnostics/eruption_analysis.hpp"
#include "io/gas_fields.hpp"
#include "io/grid_datasets.hpp"

namespace freeboard::app {

int analyse_eruptions(const EruptionAnalysisOptions& options) {
  const SnapshotSeries series = read_snapshot_series(options.run_directory, "analyse eruptions", SeriesSource::gas_frames_if_any);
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
  std::string tracer = options.tracer.empty() ? config.eruptions.tracer : options.tracer;
  FREEBOARD_CHECK(!config.tracers.empty(), CaseError,
                  "analyse eruptions: the case of '" << options.run_directory.string() << "' has no [[tracer]] to follow");
  if (tracer.empty()) tracer = config.tracers.front().name;
  const bool is_known = std::any_of(config.tracers.begin(), config.tracers.end(),
                                    [&](const casefile::TracerConfig& entry) { return entry.name == tracer; });
  FREEBOARD_CHECK(is_known, CaseError,
                  "analyse eruptions: --tracer = '" << tracer << "' is not a tracer of the case (it has '"
                                                    << config.tracers.front().name << "'" << (config.tracers.size() > 1 ? ", ..." : "") << ")");

  diagnostics::EruptionAnalysis analysis(settings, config.particles.diameter);
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const io::File file = io::File::open_read_only(paths[k]);
    const io::SnapshotGas gas = io::read_gas_fields(file);
    CellField tracer_field(gas.grid, 0.0);
    io::read_interior_field(file.root().open_group("gas"), "tracer_" + tracer, tracer_field);
    analysis.add_frame(gas.grid, gas.state, tracer_field);
    if (!options.quiet) std::fprintf(stderr, "\ranalyse eruptions: %zu of %zu frames", k + 1, paths.size());
  }
  if (!options.quiet) std::fprintf(stderr, "\n");
  analysis.finish();

  const EruptionReport report = eruption_report(analysis.events(), settings.interstitial_minimum_fluidisation_velocity);
  const auto out = options.run_directory / "from-snapshots";
  std::filesystem::create_directories(out);
  write_eruption_files(out, report, {case_text, paths.front().string(), 1, options.command_line});

  double regime_sum = 0.0;
  for (const double regime : report.regimes) regime_sum += regime;
  std::printf("frames=%zu\nsource=%s\ntracer=%s\nvoid_threshold=%.6g\ntracer_threshold=%.6g\n"
              "bubble_tracks=%zu\neruptions=%zu\n",
              paths.size(), series.is_gas_frames ? "gas-frames" : "snapshots",
              tracer.c_str(),
              settings.void_threshold, settings.tracer_threshold, analysis.tracker().tracks().size(), report.events.size());
  for (const diagnostics::ClassFrequency& frequency : report.frequencies) {
    const std::string key = "class_" + std::string(label(frequency.release_class));
    std::printf("%s=%d\n%s_fraction=%.6g\n%s_lower_95=%.6g\n%s_upper_95=%.6g\n", key.c_str(), frequency.count, key.c_str(),
                frequency.fraction, key.c_str(), frequency.interval.lower, key.c_str(), frequency.interval.upper);
  }
  std::printf("interstitial_minimum_fluidisation_velocity_m_per_s=%.6g\nmean_alpha=%.6g\noutput=%s\n",
              settings.interstitial_minimum_fluidisation_velocity,
              report.regimes.empty() ? std::nan("") : regime_sum / double(report.regimes.size()), out.string().c_str());
  return 0;
}

}  // namespace freeboard::app
