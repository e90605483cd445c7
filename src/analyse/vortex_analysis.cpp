// vortex_analysis: see vortex_analysis.hpp.
#include "analyse/vortex_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "analyse/eruption_table_reader.hpp"
#include "analyse/snapshot_series.hpp"
#include "analyse/vortex_tables.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/gas_fields.hpp"
#include "io/hdf5_attribute.hpp"
#include "io/provenance.hpp"

namespace freeboard::analyse {

namespace {

// The resolved parameters as attributes of /vortices, so that the file says how it was made.
void write_parameter_attributes(const io::Group& group, const diagnostics::VortexParameters& parameters,
                                std::size_t n_frames) {
  io::write_int64_attribute(group, "n_frames", std::int64_t(n_frames));
  io::write_double_attribute(group, "void_threshold", parameters.void_threshold);
  // NaN: every height took part.
  io::write_double_attribute(group, "surface_threshold", parameters.surface_threshold.value_or(NAN));
  io::write_int64_attribute(group, "gamma_radius", parameters.criteria.gamma_radius);
  io::write_double_attribute(group, "min_window_fraction", parameters.criteria.min_window_fraction);
  io::write_double_attribute(group, "gamma2_threshold", parameters.cores.gamma2_threshold);
  io::write_int64_attribute(group, "min_core_cells", parameters.cores.min_core_cells);
  io::write_double_attribute(group, "min_peak_gamma1", parameters.cores.min_peak_gamma1);
  io::write_double_attribute(group, "min_swirling_fraction", parameters.cores.min_swirling_fraction);
  io::write_string_attribute(group, "centre_frame",
                             parameters.cores.centre_frame == diagnostics::CentreFrame::core ? "core" : "lab");
  io::write_int64_attribute(group, "max_missed_frames", parameters.tracking.max_missed_frames);
  io::write_double_attribute(group, "search_margin_cells", parameters.tracking.search_margin_cells);
  io::write_double_attribute(group, "strength_weight", parameters.tracking.strength_weight);
  io::write_double_attribute(group, "max_height_difference_ratio", parameters.pairs.max_height_difference_ratio);
  io::write_double_attribute(group, "max_circulation_imbalance", parameters.pairs.max_circulation_imbalance);
}

void write_match_attributes(const io::Group& group, const diagnostics::MatchParameters& parameters,
                            const diagnostics::SignatureFrequency& frequency, const std::string& eruption_table) {
  io::write_string_attribute(group, "eruption_table", eruption_table);
  io::write_double_attribute(group, "frames_before_eruption", parameters.frames_before_eruption);
  io::write_double_attribute(group, "window_ratio", parameters.window_ratio);
  io::write_double_attribute(group, "minimum_rise_velocity", parameters.minimum_rise_velocity);
  io::write_double_attribute(group, "max_axis_offset_ratio", parameters.max_axis_offset_ratio);
  io::write_double_attribute(group, "max_height_difference_ratio", parameters.max_height_difference_ratio);
  io::write_double_attribute(group, "wall_band_ratio", parameters.wall_band_ratio);
  io::write_int64_attribute(group, "min_phase_frames", parameters.min_phase_frames);
  io::write_double_attribute(group, "min_phase_displacement_cells", parameters.min_phase_displacement_cells);
  io::write_int64_attribute(group, "n_eruptions", frequency.n_eruptions);
  io::write_int64_attribute(group, "n_with_toroidal_pair", frequency.n_with_signature);
  io::write_double_attribute(group, "fraction", frequency.fraction);
  io::write_double_attribute(group, "lower_95", frequency.interval.lower);
  io::write_double_attribute(group, "upper_95", frequency.interval.upper);
}

// The frames' time step (the median spacing, so that one late frame does not set it), the last time,
// the walls at the grid's x ends and the cell edges.
diagnostics::VortexSeriesExtent series_extent(const std::vector<diagnostics::VortexFrame>& frames,
                                              const StaggeredGrid& grid) {
  std::vector<double> spacings;
  for (std::size_t k = 1; k < frames.size(); ++k) spacings.push_back(frames[k].time - frames[k - 1].time);
  std::nth_element(spacings.begin(), spacings.begin() + spacings.size() / 2, spacings.end());
  diagnostics::VortexSeriesExtent extent;
  extent.frame_interval = spacings.empty() ? 0.0 : spacings[spacings.size() / 2];
  extent.first_frame_time = frames.front().time;
  extent.last_frame_time = frames.back().time;
  extent.left_wall = grid.origin[0];
  extent.right_wall = grid.origin[0] + grid.length_along(Axis::x);
  extent.cell_size = {grid.spacing[0], grid.spacing[1]};
  return extent;
}

// The default parameters with the command line's choices, each checked against its range.
diagnostics::VortexParameters parameters_from(const VortexAnalysisOptions& options) {
  diagnostics::VortexParameters parameters;
  if (options.void_threshold) {
    FREEBOARD_CHECK(*options.void_threshold > 0.0 && *options.void_threshold < 1.0, CaseError,
                    "analyse vortices: --void-threshold = " << *options.void_threshold << ", must be in (0, 1)");
    parameters.void_threshold = *options.void_threshold;
  }
  if (options.gamma_radius) {
    FREEBOARD_CHECK(*options.gamma_radius >= 1, CaseError,
                    "analyse vortices: --gamma-radius = " << *options.gamma_radius << ", must be at least 1 cell");
    parameters.criteria.gamma_radius = *options.gamma_radius;
  }
  if (options.min_core_cells) {
    FREEBOARD_CHECK(*options.min_core_cells >= 1, CaseError,
                    "analyse vortices: --min-core-cells = " << *options.min_core_cells << ", must be at least 1");
    parameters.cores.min_core_cells = *options.min_core_cells;
  }
  return parameters;
}

// The tables of one analysis and the match of the eruptions to the pairs.
struct VortexResults {
  io::ColumnTable cores, tracks, pairs, eruption_vortices;
  std::vector<diagnostics::EruptionVortexMatch> matches;
  diagnostics::SignatureFrequency frequency;
};

// Each snapshot of `series` in order, measured with one tracker and one pair history; `grid` is the last one's.
std::vector<diagnostics::VortexFrame> measure_frames(const SnapshotSeries& series,
                                                     const diagnostics::VortexParameters& parameters, bool quiet,
                                                     diagnostics::VortexTracker& tracker,
                                                     diagnostics::VortexPairHistory& pair_history,
                                                     StaggeredGrid& grid) {
  std::vector<diagnostics::VortexFrame> frames;
  for (std::size_t k = 0; k < series.paths.size(); ++k) {
    const io::File file = io::File::open_read_only(series.paths[k]);
    const io::SnapshotGas gas = io::read_gas_fields(file);
    grid = gas.grid;
    frames.push_back(
        diagnostics::measure_vortex_frame(gas.state.time, gas.grid, gas.state, parameters, tracker, pair_history));
    if (!quiet) std::fprintf(stderr, "\ranalyse vortices: %zu of %zu snapshots", k + 1, series.paths.size());
  }
  if (!quiet) std::fprintf(stderr, "\n");
  return frames;
}

// The CSV tables and vortices.h5 under `out`; the eruption table and its match only when matching.
void write_results(const std::filesystem::path& out, const VortexResults& results, const io::RunProvenance& provenance,
                   const diagnostics::VortexParameters& parameters, std::size_t n_frames,
                   const diagnostics::MatchParameters& match_parameters, const std::filesystem::path& eruption_table) {
  const bool is_matching = !eruption_table.empty();
  std::filesystem::create_directories(out);
  io::write_text_atomically(out / "vortex_cores.csv", [&](std::ostream& file) { io::write_csv(file, results.cores); });
  io::write_text_atomically(out / "vortex_tracks.csv",
                            [&](std::ostream& file) { io::write_csv(file, results.tracks); });
  io::write_text_atomically(out / "vortex_pairs.csv", [&](std::ostream& file) { io::write_csv(file, results.pairs); });
  if (is_matching)
    io::write_text_atomically(out / "eruption_vortices.csv",
                              [&](std::ostream& file) { io::write_csv(file, results.eruption_vortices); });
  io::write_hdf5_atomically(out / "vortices.h5", [&](const io::File& file) {
    io::write_run_provenance(file, provenance);
    const io::Group group = file.root().create_group("vortices");
    write_parameter_attributes(group, parameters, n_frames);
    io::write_table_group(group, "cores", results.cores, "vortex_core");
    io::write_table_group(group, "tracks", results.tracks, "vortex_track");
    io::write_table_group(group, "pairs", results.pairs, "vortex_pair");
    if (!is_matching) return;
    io::write_table_group(group, "eruptions", results.eruption_vortices, "eruption");
    write_match_attributes(group.open_group("eruptions"), match_parameters, results.frequency, eruption_table.string());
  });
}

// The key=value summary on stdout; with an eruption table, the match of each eruption too.
void print_summary(const VortexResults& results, const diagnostics::VortexParameters& parameters,
                   std::size_t n_snapshots, const std::filesystem::path& out,
                   const std::filesystem::path& eruption_table) {
  std::printf(
      "snapshots=%zu\nvoid_threshold=%.6g\nsurface_threshold=%.6g\ngamma_radius=%d\nmin_core_cells=%d\n"
      "vortex_cores=%zu\nvortex_tracks=%zu\nvortex_pairs=%zu\noutput=%s\n",
      n_snapshots, parameters.void_threshold, parameters.surface_threshold.value_or(NAN),
      parameters.criteria.gamma_radius, parameters.cores.min_core_cells, results.cores.n_rows(),
      results.tracks.n_rows(), results.pairs.n_rows(), out.string().c_str());
  if (eruption_table.empty()) return;
  const diagnostics::SignatureFrequency& frequency = results.frequency;
  std::printf(
      "eruption_table=%s\neruptions=%d\neruptions_with_toroidal_pair=%d\ntoroidal_pair_fraction=%.6g\n"
      "toroidal_pair_lower_95=%.6g\ntoroidal_pair_upper_95=%.6g\n",
      eruption_table.string().c_str(), frequency.n_eruptions, frequency.n_with_signature, frequency.fraction,
      frequency.interval.lower, frequency.interval.upper);
  // Whether and when each eruption left a signature; the rest is in eruption_vortices.csv.
  for (const diagnostics::EruptionVortexMatch& match : results.matches) {
    std::printf("eruption_%zu_status=%s\n", match.eruption, std::string(name(match.status)).c_str());
    if (match.has_signature()) std::printf("eruption_%zu_delay_s=%.6g\n", match.eruption, match.delay);
  }
}

}  // namespace

int analyse_vortices(const VortexAnalysisOptions& options) {
  // 1. The parameters, the snapshots and the eruptions to match.
  const diagnostics::VortexParameters parameters = parameters_from(options);
  const SnapshotSeries series =
      read_snapshot_series(options.run_directory, "analyse vortices", SeriesSource::gas_frames_if_any);
  const bool is_matching = !options.eruption_table.empty();
  const std::vector<diagnostics::EruptionEvent> eruptions =
      is_matching ? read_eruption_table(options.eruption_table) : std::vector<diagnostics::EruptionEvent>{};

  // 2. The cores, tracks and pairs of every frame.
  diagnostics::VortexTracker tracker(parameters.tracking);
  diagnostics::VortexPairHistory pair_history;
  StaggeredGrid grid;
  const std::vector<diagnostics::VortexFrame> frames =
      measure_frames(series, parameters, options.quiet, tracker, pair_history, grid);

  // 3. The tables and the match of the eruptions to the pairs.
  VortexResults results;
  results.cores = vortex_core_table(frames);
  results.tracks = vortex_track_table(tracker.tracks());
  results.pairs = vortex_pair_table(pair_history.records());
  const diagnostics::MatchParameters match_parameters;
  results.matches = diagnostics::match_eruptions_to_vortex_pairs(eruptions, pair_history.records(),
                                                                 series_extent(frames, grid), match_parameters);
  results.frequency = diagnostics::signature_frequency(results.matches);
  results.eruption_vortices = eruption_vortex_table(results.matches, eruptions);

  // 4. The files and the summary.
  const auto out =
      options.output_directory.empty() ? options.run_directory / "from-snapshots" : options.output_directory;
  const io::RunProvenance provenance{series.case_text, series.paths.front().string(), 1, options.command_line};
  write_results(out, results, provenance, parameters, frames.size(), match_parameters, options.eruption_table);
  print_summary(results, parameters, series.paths.size(), out, options.eruption_table);
  return 0;
}

}  // namespace freeboard::analyse
