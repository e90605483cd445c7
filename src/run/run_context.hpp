// RunContext: what the writers of one run (run/output_schedule.hpp) share: the case, the options, the
// output folder and provenance, the simulation with its time-loop state (counters kept in the
// checkpoint), the CSV logs, the on-the-fly eruption analysis, run.log and its progress reports.
// Plain data; each writer file says what it reads and writes.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analyse/eruption_monitor.hpp"
#include "casefile/case_config.hpp"
#include "io/dem_checkpoint.hpp"
#include "io/provenance.hpp"
#include "run/case_run.hpp"
#include "run/csv_log.hpp"
#include "run/progress_report.hpp"
#include "run/run_journal.hpp"
#include "run/simulation.hpp"

namespace freeboard::run {

// The CSV logs of a run; those the model has no rows for stay closed. The columns of probe_points.csv
// depend on the tracers, so they are held here beside their log (run/probe_writer.hpp).
struct RunLogs {
  CsvLog flow_steps, tracer_budget, bubbles, bed_surface, particle_probes, point_probes;
  std::vector<std::string> point_probe_column_names;
  std::vector<io::LogColumn> point_probe_columns;
  void flush() {
    for (CsvLog* log : {&flow_steps, &tracer_budget, &bubbles, &bed_surface, &particle_probes, &point_probes})
      log->flush();
  }
};

struct RunContext {
  const casefile::CaseConfig& config;
  const RunOptions& options;
  std::filesystem::path out;
  io::RunProvenance provenance;
  std::unique_ptr<Simulation> simulation;
  io::TimeLoopState loop;
  RunLogs logs;
  std::unique_ptr<analyse::EruptionMonitor> eruptions;  // with [eruptions] on_the_fly and gas frames
  std::unique_ptr<RunJournal> journal;
  std::unique_ptr<ProgressReport> progress;
  std::int64_t start_loop_steps = 0;  // loop steps done when this start of the run began

  std::filesystem::path checkpoint_path() const { return out / "checkpoint.h5"; }
  // Time-loop steps done: gas steps of the coupled model, DEM steps of the particle-only one.
  std::int64_t loop_steps() const {
    return simulation->has_gas() ? std::int64_t(simulation->gas().state().n_steps) : simulation->dem().step_count();
  }
  // Loop steps done since this start of the run (fresh or resumed) began.
  std::int64_t steps_since_start() const { return loop_steps() - start_loop_steps; }
};

}  // namespace freeboard::run
