// case_run: the time loop of `freeboard run`; see case_run.hpp.
#include "run/case_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

#include "analyse/bubble_log.hpp"
#include "run/case_to_dem.hpp"
#include "analyse/eruption_monitor.hpp"
#include "run/finished_run_averages.hpp"
#include "run/progress_line.hpp"
#include "run/run_log.hpp"
#include "run/run_checkpoint.hpp"
#include "run/stop_signal.hpp"
#include "core/error.hpp"
#include "core/wall_clock.hpp"
#include "diagnostics/particle_cell_velocity.hpp"
#include "io/atomic_file.hpp"
#include "io/average_fields.hpp"
#include "io/gas_fields.hpp"
#include "io/particle_snapshot.hpp"
#include "io/provenance.hpp"
#include "io/tracer_fields.hpp"
#include "io/xdmf_series.hpp"

namespace freeboard::run {

namespace {

// Time-loop steps done: gas steps of the coupled model, DEM steps of the particle-only one.
std::int64_t loop_steps_of(const Simulation& simulation) {
  return simulation.has_gas() ? std::int64_t(simulation.gas().state().n_steps) : simulation.dem().step_count();
}

// Totals of the per-step wall times, for the summary.
struct PhaseSeconds {
  double dem = 0.0, coupling = 0.0, gas = 0.0, tracers = 0.0, output = 0.0;
  double outer_iterations = 0.0;
  std::int64_t n_flow_steps = 0;
};

// One line per gas step; the tracer columns are zero without tracers.
void append_flow_step(std::ofstream& log, std::int64_t step, double time, const LoopStepReport& step_report) {
  const CoupledStepReport& report = *step_report.coupled;
  const scalar::TracerStepReport tracers = step_report.tracers.value_or(scalar::TracerStepReport{});
  char line[768];
  std::snprintf(line, sizeof(line),
                "%lld,%.17g,%d,%.6e,%.6e,%.6e,%.6e,%d,%.6e,%.6e,%.6e,%d,%ld,%ld,%.6e,%.6e,%.17g,%.17g,%.6e\n",
                static_cast<long long>(step), time, report.flow.outer_iterations, report.flow.mass_residual,
                report.flow.momentum_residual, report.flow.final_mass_residual, report.flow.courant_number,
                report.flow.linear_iterations, report.dem_seconds, report.coupling_seconds, report.gas_seconds,
                tracers.n_sub_steps, tracers.n_explicit_rhs_evaluations + tracers.n_implicit_rhs_evaluations,
                tracers.n_linear_iterations, tracers.largest_courant_number, tracers.carrier_density_drift,
                tracers.smallest_mass_fraction, tracers.largest_mass_fraction, step_report.tracer_seconds);
  log << line;
}

constexpr const char* flow_log_header =
    "step,time_s,outer_iterations,mass_residual,momentum_residual,final_mass_residual,courant_number,"
    "linear_iterations,dem_s,coupling_s,gas_s,tracer_sub_steps,tracer_rhs_evaluations,tracer_linear_iterations,"
    "tracer_courant_number,tracer_carrier_drift,tracer_smallest_mass_fraction,tracer_largest_mass_fraction,tracer_s\n";

// The tracer mass budget at one output: one row per tracer.
void append_budget(std::ofstream& log, double time, const scalar::TracerTransport& tracers) {
  for (int k = 0; k < tracers.n_tracers(); ++k) {
    const scalar::TracerBudget budget = tracers.budget(k);
    char line[512];
    std::snprintf(line, sizeof(line), "%.17g,%s,%.17g,%.17g,%.17g\n", time, tracers.names()[k].c_str(), budget.in_domain,
                  budget.injected, budget.outflow);
    log << line;
  }
  log.flush();
}

}  // namespace

int run_case(const casefile::CaseConfig& config, const RunOptions& options) {
  const auto& out = options.output_directory;
  std::filesystem::create_directories(out);
  const io::RunProvenance provenance{config.resolved_text, config.source_path, options.threads, options.command_line};
  const auto checkpoint_path = out / "checkpoint.h5";

  // 1. The simulation, fresh or from the checkpoint.
  std::unique_ptr<Simulation> simulation;
  io::TimeLoopState loop;
  if (options.resume) {
    const casefile::CaseConfig finished =
        casefile::read_case_text(read_checkpoint_origin(checkpoint_path).case_text, checkpoint_path.string() + ":/run/case_text");
    ResumedRun resumed = resume_from_checkpoint(checkpoint_path, config);
    simulation = std::move(resumed.simulation);
    loop = std::move(resumed.loop);
    if (resumed.is_from_compact_checkpoint)
      std::fprintf(stderr, "note: resuming from a compact checkpoint (io/compact_checkpoint.hpp): the run continues "
                           "its state rounded to single precision, not bit for bit\n");
    // Before the averages of a finished run grow past its window (run/finished_run_averages.hpp).
    if (const auto kept = keep_finished_run_averages(out, finished, loop_steps_of(*simulation), simulation->step_length(), config))
      std::printf("kept_averages=%s\n", kept->string().c_str());
  } else {
    simulation = std::make_unique<Simulation>(config, initial_particles(config));
  }
  std::int64_t& n_snapshots = loop.counters["snapshots"];
  std::int64_t& n_checkpoints = loop.counters["checkpoints"];

  io::XdmfSeries series(out / "particles.xmf");
  for (std::int64_t k = 0; k < n_snapshots; ++k) {
    const auto path = out / io::particle_snapshot_file_name(k);
    if (std::filesystem::exists(path)) series.add_snapshot(path);
  }
  auto write_snapshot_file = [&](const std::filesystem::path& path) {
    const dem::DemSolver& dem = simulation->dem();
    std::function<void(const io::File&)> gas_fields;
    if (simulation->has_gas())
      gas_fields = [&](const io::File& file) {
        io::write_gas_fields(file, simulation->gas().grid(), simulation->gas().state());
        if (simulation->has_tracers()) io::write_tracer_fields(file, simulation->tracers());
      };
    io::write_particle_snapshot(path, dem.particles(), dem.time(), dem.step_count(), provenance, gas_fields);
  };
  // Gas frames: /gas, the cell particle velocity (for the dome's motion in the eruption analysis) and the
  // tracers, without the particles, at the multiples of their interval (the interval may change on a
  // resume, so the next frame time follows from the time, the numbering from the checkpoint).
  std::int64_t& n_gas_frames = loop.counters["gas_frames"];
  const double gas_frame_interval = simulation->has_gas() ? config.output.gas_frame_interval : 0.0;
  // The on-the-fly eruption analysis reads each frame back from its file, as `analyse eruptions` does
  // (analyse/eruption_monitor.hpp); resuming, it first replays the frames written up to the checkpoint.
  std::unique_ptr<analyse::EruptionMonitor> eruptions;
  if (config.eruptions.on_the_fly && gas_frame_interval > 0.0) {
    eruptions = std::make_unique<analyse::EruptionMonitor>(config.eruptions.settings, config.particles.diameter,
                                                  analyse::eruption_tracer(config, "", "run", out));
    // After a resume from a compact checkpoint the earlier frames stayed on another machine: the
    // analysis starts at the first frame written after it (io/compact_checkpoint.hpp).
    const auto first = loop.counters.find("first_gas_frame");
    for (std::int64_t k = first == loop.counters.end() ? 0 : first->second; k < n_gas_frames; ++k)
      eruptions->add_frame(out / io::gas_frame_file_name(k));
  }
  auto write_gas_frame = [&] {
    const auto path = out / io::gas_frame_file_name(n_gas_frames++);
    io::write_hdf5_atomically(path, [&](const io::File& file) {
      io::write_run_provenance(file, provenance);
      const StaggeredGrid& grid = simulation->gas().grid();
      io::write_gas_fields(file, grid, simulation->gas().state());
      io::write_particle_velocity(file, grid, diagnostics::cell_particle_velocity(grid, simulation->dem().particles()));
      if (simulation->has_tracers()) io::write_tracer_fields(file, simulation->tracers());
    });
    if (eruptions) eruptions->add_frame(path);
  };
  auto write_eruption_tables = [&] {
    if (eruptions) analyse::write_eruption_files(out, eruptions->report(), provenance);
  };
  auto write_checkpoint = [&]() {
    const dem::DemSolver& dem = simulation->dem();
    loop.time = dem.time();
    loop.step = dem.step_count();
    loop.n_steps_since_sort = dem.steps_since_sort();
    loop.counters["forces_are_current"] = dem.forces_are_current() ? 1 : 0;
    write_run_checkpoint(checkpoint_path, *simulation, loop, provenance);
    write_eruption_tables();
  };

  // Resuming, every log is cut back to the checkpoint's step (run/run_log.hpp).
  std::ofstream flow_log, budget_log, bubbles_log, surface_log;
  const std::optional<LogResume> log_resume =
      options.resume ? std::optional<LogResume>(LogResume{loop.time, simulation->step_length()}) : std::nullopt;
  if (simulation->has_bubble_tracker()) {
    bubbles_log = open_run_log(out / "bubbles.csv", analyse::bubbles_log_header, 0, log_resume);
    surface_log = open_run_log(out / "bed_surface.csv", analyse::bed_surface_log_header, 0, log_resume);
  }
  if (simulation->has_gas()) flow_log = open_run_log(out / "flow_steps.csv", flow_log_header, 1, log_resume);
  if (simulation->has_tracers())
    budget_log = open_run_log(out / "tracer_budget.csv", "time_s,tracer,in_domain_kg,injected_kg,outflow_kg\n", 0, log_resume);
  auto flush_logs = [&] {
    for (std::ofstream* log : {&flow_log, &budget_log, &bubbles_log, &surface_log})
      if (log->is_open()) log->flush();
  };

  // 2. The time loop.
  install_stop_handlers();
  const double h = simulation->step_length();
  const double snapshot_interval = config.output.snapshot_interval;
  const double checkpoint_interval = config.output.checkpoint_interval;
  const auto n_steps = std::int64_t(std::llround(config.run.end_time / h));
  PhaseSeconds seconds;
  auto timed_output = [&](auto&& write) {
    const auto start = std::chrono::steady_clock::now();
    write();
    seconds.output += seconds_since(start);
  };
  auto write_numbered_snapshot = [&] {
    const auto path = out / io::particle_snapshot_file_name(n_snapshots++);
    write_snapshot_file(path);
    series.add_snapshot(path);
    if (simulation->has_tracers()) append_budget(budget_log, simulation->time(), simulation->tracers());
    if (simulation->has_averages() && simulation->averages().has_samples())
      io::write_average_file(out / "averages.h5", simulation->averages(), provenance);
    flush_logs();
  };
  if (!options.resume && snapshot_interval > 0.0) timed_output(write_numbered_snapshot);
  // The first multiple of the interval after the current time (a resumed run wrote the frame at its
  // checkpoint time before the checkpoint).
  auto gas_frame_time_after = [&](double time) { return std::ceil((time + 0.5 * h) / gas_frame_interval) * gas_frame_interval; };
  double next_gas_frame_time = 0.0;
  if (gas_frame_interval > 0.0) {
    if (!options.resume) timed_output(write_gas_frame);
    next_gas_frame_time = gas_frame_time_after(simulation->time());
  }

  // A run may end once the on-the-fly analysis has counted enough eruptions, checked after each frame
  // and before the first step (a resume whose replayed frames already hold them).
  auto has_enough_eruptions = [&] {
    return eruptions && config.eruptions.stop_after > 0 &&
           std::int64_t(eruptions->analysis().n_events()) >= config.eruptions.stop_after;
  };
  ProgressLine progress(options.quiet, config.run.end_time, simulation->dem().particles().size());
  const auto wall_start = std::chrono::steady_clock::now();
  std::int64_t session_steps = 0;
  bool stopped_by_signal = false, paused = false;
  while (loop_steps_of(*simulation) < n_steps && !has_enough_eruptions()) {
    if (stop_was_requested()) {
      stopped_by_signal = true;
      break;
    }
    if (options.max_steps > 0 && session_steps >= options.max_steps) {
      paused = true;
      break;
    }
    LoopStepReport report;
    try {
      report = simulation->step();
    } catch (const SolverError& error) {
      progress.finish();
      const bool has_checkpoint = std::filesystem::exists(checkpoint_path);
      throw SolverError(std::string(error.what()) +
                        (has_checkpoint ? "\nthe last good checkpoint is kept: " + checkpoint_path.string()
                                        : std::string("\nno checkpoint was written before the failure")));
    }
    ++session_steps;
    const double time = simulation->time();
    if (report.bubbles) analyse::append_bubble_frame(bubbles_log, surface_log, *report.bubbles);
    if (report.coupled) {
      append_flow_step(flow_log, loop_steps_of(*simulation), time, report);
      seconds.dem += report.coupled->dem_seconds;
      seconds.coupling += report.coupled->coupling_seconds;
      seconds.gas += report.coupled->gas_seconds;
      seconds.tracers += report.tracer_seconds;
      seconds.outer_iterations += report.coupled->flow.outer_iterations;
      ++seconds.n_flow_steps;
    }
    progress.update(time, simulation->dem().step_count());
    if (snapshot_interval > 0.0 && time >= double(n_snapshots) * snapshot_interval - 0.5 * h)
      timed_output(write_numbered_snapshot);
    if (gas_frame_interval > 0.0 && time >= next_gas_frame_time - 0.5 * h) {
      timed_output(write_gas_frame);
      next_gas_frame_time = gas_frame_time_after(time);
    }
    if (checkpoint_interval > 0.0 && time >= double(n_checkpoints + 1) * checkpoint_interval - 0.5 * h) {
      ++n_checkpoints;
      // The logs first: on disk they then hold every row up to the checkpoint (run/run_log.hpp).
      flush_logs();
      timed_output(write_checkpoint);
    }
  }
  progress.finish();
  flush_logs();

  // 3. The final state and checkpoint.
  timed_output([&] { write_snapshot_file(out / "final.h5"); });
  if (simulation->has_averages() && simulation->averages().has_samples())
    timed_output([&] { io::write_average_file(out / "averages.h5", simulation->averages(), provenance); });
  timed_output(write_checkpoint);
  const double wall_seconds = seconds_since(wall_start);

  const dem::DemSolver& dem = simulation->dem();
  const auto& statistics = dem.contact_statistics();
  const char* status = stopped_by_signal ? "stopped" : paused ? "paused" : "finished";
  const bool ended_by_eruptions = !stopped_by_signal && !paused && loop_steps_of(*simulation) < n_steps;
  std::printf("status=%s\nmodel=%s\nsimulated_time_s=%.9g\nsteps=%lld\nsession_steps=%lld\nparticles=%zu\nthreads=%d\nwall_s=%.3f\n",
              status, std::string(casefile::name(config.run.model)).c_str(), dem.time(),
              static_cast<long long>(dem.step_count()), static_cast<long long>(session_steps), dem.particles().size(),
              options.threads, wall_seconds);
  const double dem_steps_this_session = double(session_steps) * std::llround(h / config.run.time_step);
  std::printf("particle_steps_per_second=%.4g\ncontacts=%lld\nwall_contacts=%lld\nlargest_overlap_m=%.4g\nsnapshots=%lld\n",
              dem_steps_this_session * double(dem.particles().size()) / std::max(wall_seconds, 1e-9),
              static_cast<long long>(statistics.n_contacts), static_cast<long long>(statistics.n_wall_contacts),
              statistics.largest_overlap, static_cast<long long>(n_snapshots));
  if (simulation->has_gas()) {
    const double total = std::max(wall_seconds, 1e-9);
    std::printf("flow_steps=%lld\nouter_iterations_per_flow_step=%.2f\n",
                static_cast<long long>(loop_steps_of(*simulation)),
                seconds.outer_iterations / double(std::max<std::int64_t>(seconds.n_flow_steps, 1)));
    std::printf("share_dem=%.3f\nshare_coupling=%.3f\nshare_gas=%.3f\nshare_tracers=%.3f\nshare_output=%.3f\n",
                seconds.dem / total, seconds.coupling / total, seconds.gas / total, seconds.tracers / total,
                seconds.output / total);
  }
  if (eruptions) {
    std::printf("eruptions_with_closed_windows=%zu\n", eruptions->analysis().n_events());
    if (ended_by_eruptions) std::printf("finished_by=eruptions.stop_after\n");
  }
  std::printf("output=%s\n", out.string().c_str());
  return stopped_by_signal ? 130 : 0;
}

}  // namespace freeboard::run
