// vortex_analysis: `freeboard analyse vortices DIR`, the freeboard vortices of a run found and tracked
// in its saved snapshots.
//
// Reads the gas frames DIR/gas_NNNNNN.h5 in order when the run wrote them, else DIR/particles_NNNNNN.h5
// (analyse/snapshot_series.hpp, as `freeboard analyse` does), and
// gives the gas of each to the one vortex-frame function (diagnostics/vortex_frame.hpp: the masked
// plane, Gamma1/Gamma2/lambda_ci, cores, tracks, counter-rotating pairs), the tracker and the pair
// history carried from frame to frame. Writes DIR/from-snapshots/ (or --out's directory) vortex_cores.csv, vortex_tracks.csv,
// vortex_pairs.csv (analyse/vortex_tables.hpp) and vortices.h5 with the same tables (/vortices/cores,
// /tracks, /pairs; the parameters as attributes of /vortices; /run), each atomically, and prints
// key=value lines. The options override VortexParameters' defaults. Does not step anything.
//
// With `--eruptions FILE` (an eruptions.csv of `freeboard analyse eruptions`, analyse/eruption_table_reader.hpp)
// it also answers, per eruption, whether a toroidal pair followed it (diagnostics/eruption_vortex_match.hpp,
// MatchParameters' defaults; the frame interval is the median spacing of the frame times, the walls the
// grid's x ends) and writes DIR/from-snapshots/eruption_vortices.csv and /vortices/eruptions (the same
// table; the match parameters and the run's fraction with its Wilson 95 % interval as attributes), with
// key=value lines for the fraction. The eruption table is read back, not recomputed in the same pass: each
// analysis keeps its own thresholds and one code path, an eruption table of a sensitivity variant (another
// --void-threshold) can be matched without re-running it, and the eruption analysis, which needs the
// case's tracer, stays out of the vortex one.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace freeboard::analyse {

struct VortexAnalysisOptions {
  std::filesystem::path run_directory;
  std::optional<double> void_threshold;  // a cell is gas above it [-], in (0, 1)
  std::optional<int> gamma_radius;       // half-width of the Graftieaux window [cells], >= 1
  std::optional<int> min_core_cells;     // >= 1
  std::filesystem::path eruption_table;  // an eruptions.csv to match the pairs to; empty: none
  bool quiet = false;
  std::string command_line;
  std::filesystem::path output_directory;  // empty: DIR/from-snapshots
};

// Returns 0; throws CaseError for a directory without snapshots, an option out of range (naming the
// option and value) or an eruption table that does not exist, IoError for an unreadable snapshot or
// eruption table.
int analyse_vortices(const VortexAnalysisOptions& options);

}  // namespace freeboard::analyse
