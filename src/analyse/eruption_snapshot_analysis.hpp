// eruption_snapshot_analysis: `freeboard analyse eruptions DIR`, bubble eruptions and their tracer
// release patterns (diagnostics/eruption_analysis.hpp) from the saved frames of a run.
//
// Reads DIR/gas_NNNNNN.h5 (output.gas_frame_interval) from 0 up to the first missing number or, when a
// run wrote none, DIR/particles_NNNNNN.h5, which hold the same /gas and tracers; the case comes from the
// first file's /run/case_text. The cell particle velocity, from which the apex velocity is taken (the
// dome shell's particles), is a gas frame's /gas/particle_velocity, or for a snapshot the same
// deposition (diagnostics/particle_cell_velocity.hpp) of its particles; gas frames written before it
// was stored have none, and their eruptions fall back to dy_s/dt at the apex (the table's
// apex_velocity_source says which). Each frame goes to one EruptionAnalysis, the class that a run can
// feed on the fly. The thresholds are the case's [eruptions] keys; the command line may override the bubble's
// void threshold and the pocket's tracer threshold (the sensitivity scan of the release-pattern rule), the
// interstitial minimum-fluidisation velocity u_i of alpha = u_b/u_i, and the tracer. Writes
// DIR/from-snapshots/ (or --out's directory, for a threshold scan) eruptions.csv, release_classes.csv
// and eruptions.h5 (analyse/eruption_table.hpp) and
// key=value lines on stdout. The frames are only read, so a run still writing them can be analysed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace freeboard::analyse {

struct EruptionAnalysisOptions {
  std::filesystem::path run_directory;
  std::optional<double> void_threshold;                              // eps_b [-], in (0, 1)
  std::optional<double> tracer_threshold;                            // c_th / max c in the bubble [-], in (0, 1]
  std::optional<double> interstitial_minimum_fluidisation_velocity;  // u_i [m/s], >= 0
  std::string tracer;                                                // empty: [eruptions] tracer, else the case's first
  bool quiet = false;
  std::string command_line;
  std::filesystem::path output_directory;  // empty: DIR/from-snapshots
};

// Returns 0; throws CaseError for a directory without frames, a case without the tracer or an option
// out of range (naming the option and value), IoError for an unreadable frame.
int analyse_eruptions(const EruptionAnalysisOptions& options);

}  // namespace freeboard::analyse
