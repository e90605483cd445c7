// EruptionMonitor: see eruption_monitor.hpp.
#include "analyse/eruption_monitor.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "diagnostics/particle_cell_velocity.hpp"
#include "io/gas_fields.hpp"
#include "io/grid_datasets.hpp"
#include "io/particle_snapshot.hpp"

namespace freeboard::analyse {

std::string eruption_tracer(const casefile::CaseConfig& config, const std::string& requested,
                            const std::string& command, const std::filesystem::path& run_directory) {
  FREEBOARD_CHECK(!config.tracers.empty(), CaseError,
                  command << ": the case of '" << run_directory.string() << "' has no [[tracer]] to follow");
  const std::string tracer = !requested.empty()                 ? requested
                             : !config.eruptions.tracer.empty() ? config.eruptions.tracer
                                                                : config.tracers.front().name;
  const bool is_known = std::any_of(config.tracers.begin(), config.tracers.end(),
                                    [&](const casefile::TracerConfig& entry) { return entry.name == tracer; });
  FREEBOARD_CHECK(is_known, CaseError,
                  command << ": " << (requested.empty() ? "[eruptions] tracer" : "--tracer") << " = '" << tracer
                          << "' is not a tracer of the case (it has '" << config.tracers.front().name << "'"
                          << (config.tracers.size() > 1 ? ", ..." : "") << ")");
  return tracer;
}

EruptionMonitor::EruptionMonitor(const diagnostics::EruptionSettings& settings, double particle_diameter,
                                 std::string tracer)
    : m_settings(settings), m_analysis(settings, particle_diameter), m_tracer(std::move(tracer)) {}

void EruptionMonitor::add_frame(const std::filesystem::path& path, bool is_particle_snapshot) {
  const io::File file = io::File::open_read_only(path);
  io::SnapshotGas gas = io::read_gas_fields(file);
  CellField tracer(gas.grid, 0.0);
  io::read_interior_field(file.root().open_group("gas"), "tracer_" + m_tracer, tracer);
  // A snapshot has the particles themselves; a gas frame has their cell velocity, or none if it is older.
  if (is_particle_snapshot)
    gas.particle_velocity = diagnostics::cell_particle_velocity(gas.grid, io::read_particle_snapshot(path).particles);
  if (gas.particle_velocity.empty()) ++m_n_without_velocity;
  m_analysis.add_frame(gas.grid, gas.state, tracer, gas.particle_velocity);
  ++m_n_frames;
}

EruptionReport EruptionMonitor::report() const {
  diagnostics::EruptionAnalysis finished = m_analysis;
  finished.finish();
  return eruption_report(finished.events(), m_settings.interstitial_minimum_fluidisation_velocity);
}

}  // namespace freeboard::analyse
