// EruptionMonitor: the release-pattern analysis (diagnostics/eruption_analysis.hpp) fed with saved
// frames, one file at a time: `freeboard analyse eruptions DIR` feeds it a run's frames afterwards, and a
// run with [eruptions] on_the_fly feeds it each gas frame right after writing it. Reading the frame from
// its file on the fly too makes the two one code path to the bit: the run's tables are the ones the
// command gives on the same frames. Nothing of the analysis is checkpointed: a resumed run replays its
// own gas frames up to the checkpoint, which rebuilds the analysis exactly, so an interrupted run ends
// with the tables of an uninterrupted one.
//
// A frame is a gas frame (gas_NNNNNN.h5: /gas with the cell particle velocity, or without it in frames
// written before it was stored) or a particle snapshot (particles_NNNNNN.h5, whose particles give the
// cell particle velocity by the same deposition, diagnostics/particle_cell_velocity.hpp). The tracer
// followed is the command line's, else [eruptions] tracer, else the case's first.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "analyse/eruption_table.hpp"
#include "casefile/case_config.hpp"
#include "diagnostics/eruption_analysis.hpp"

namespace freeboard::analyse {

// The tracer the analysis of `config` follows: `requested` when given, else [eruptions] tracer, else the
// first [[tracer]]. Throws CaseError, naming `command` and the run directory, when the case has no
// tracer or `requested` is not one of them.
std::string eruption_tracer(const casefile::CaseConfig& config, const std::string& requested,
                            const std::string& command, const std::filesystem::path& run_directory);

class EruptionMonitor {
 public:
  EruptionMonitor(const diagnostics::EruptionSettings& settings, double particle_diameter, std::string tracer);

  // Reads the frame at `path` (a gas frame unless `is_particle_snapshot`) and feeds it to the analysis.
  void add_frame(const std::filesystem::path& path, bool is_particle_snapshot = false);

  std::size_t n_frames() const { return m_n_frames; }
  // Frames that came without the cell particle velocity (their eruptions fall back to dy_s/dt).
  std::size_t n_frames_without_particle_velocity() const { return m_n_without_velocity; }
  const std::string& tracer() const { return m_tracer; }
  const diagnostics::EruptionAnalysis& analysis() const { return m_analysis; }

  // The eruptions so far, those whose windows are still open finished as incomplete (on a copy, so
  // that the analysis goes on); write_eruption_files (eruption_table.hpp) writes its tables.
  EruptionReport report() const;

 private:
  diagnostics::EruptionSettings m_settings;
  diagnostics::EruptionAnalysis m_analysis;
  std::string m_tracer;
  std::size_t m_n_frames = 0, m_n_without_velocity = 0;
};

}  // namespace freeboard::analyse
