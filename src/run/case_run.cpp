// case_run: the time loop of `freeboard run`; see case_run.hpp.
#include "run/case_run.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "casefile/case_notes.hpp"
#include "core/error.hpp"
#include "core/wall_clock.hpp"
#include "io/xdmf_series.hpp"
#include "run/case_to_dem.hpp"
#include "run/checkpoint_writer.hpp"
#include "run/finished_run_averages.hpp"
#include "run/gas_frame_writer.hpp"
#include "run/log_writers.hpp"
#include "run/output_schedule.hpp"
#include "run/probe_writer.hpp"
#include "run/progress_line.hpp"
#include "run/run_checkpoint.hpp"
#include "run/run_context.hpp"
#include "run/run_summary.hpp"
#include "run/snapshot_writer.hpp"
#include "run/stop_signal.hpp"

namespace freeboard::run {

namespace {

// Restores the simulation from OUT/checkpoint.h5; the notes a resume gives go to `warnings` (and, as
// always, the compact-checkpoint note to stderr and the kept averages to stdout).
void resume_simulation(RunContext& context, std::vector<std::string>& warnings) {
  const auto checkpoint_path = context.checkpoint_path();
  const casefile::CaseConfig finished = casefile::read_case_text(read_checkpoint_origin(checkpoint_path).case_text,
                                                                 checkpoint_path.string() + ":/run/case_text");
  ResumedRun resumed = resume_from_checkpoint(checkpoint_path, context.config);
  context.simulation = std::move(resumed.simulation);
  context.loop = std::move(resumed.loop);
  if (resumed.is_from_compact_checkpoint) {
    const std::string note =
        "resuming from a compact checkpoint (io/compact_checkpoint.hpp): the run continues "
        "its state rounded to single precision, not bit for bit";
    std::fprintf(stderr, "note: %s\n", note.c_str());
    warnings.push_back(note);
  }
  // Before the averages of a finished run grow past its window (run/finished_run_averages.hpp).
  if (const auto kept = keep_finished_run_averages(context.out, finished, context.loop_steps(),
                                                   context.simulation->step_length(), context.config)) {
    std::printf("kept_averages=%s\n", kept->string().c_str());
    warnings.push_back("the averages of the finished run are kept in " + kept->string());
  }
}

// Why the loop stops: the status of the summary and the words of run.log.
struct StopReason {
  enum class Kind { finished, finished_by_eruptions, stopped_by_signal, paused } kind;
  std::string text;
};

// Why the loop stops before the next step, or nothing to go on.
std::optional<StopReason> stop_reason(const RunContext& context, std::int64_t n_steps) {
  using Kind = StopReason::Kind;
  const casefile::CaseConfig& config = context.config;
  if (context.loop_steps() >= n_steps) return StopReason{Kind::finished, "finished at run.end_time"};
  if (context.eruptions && config.eruptions.stop_after > 0 &&
      std::int64_t(context.eruptions->analysis().n_events()) >= config.eruptions.stop_after)
    return StopReason{Kind::finished_by_eruptions, "finished by eruptions.stop_after = " +
                                                       std::to_string(config.eruptions.stop_after) + " eruptions"};
  if (stop_was_requested()) return StopReason{Kind::stopped_by_signal, "stopped by a signal (SIGINT or SIGTERM)"};
  if (context.options.max_steps > 0 && context.steps_since_start() >= context.options.max_steps)
    return StopReason{Kind::paused, "paused by --max-steps " + std::to_string(context.options.max_steps)};
  return std::nullopt;
}

// The status word of the key=value summary.
const char* status_of(StopReason::Kind kind) {
  switch (kind) {
    case StopReason::Kind::stopped_by_signal: return "stopped";
    case StopReason::Kind::paused: return "paused";
    default: return "finished";
  }
}

// One step; a failed health check is logged and rethrown with what became of the checkpoint.
LoopStepReport checked_step(RunContext& context, ProgressLine& progress_line) {
  try {
    return context.simulation->step();
  } catch (const SolverError& error) {
    progress_line.finish();
    const bool has_checkpoint = std::filesystem::exists(context.checkpoint_path());
    const std::string message =
        std::string(error.what()) + (has_checkpoint
                                         ? "\nthe last good checkpoint is kept: " + context.checkpoint_path().string()
                                         : std::string("\nno checkpoint was written before the failure"));
    context.journal->stop("solver error: " + message);
    throw SolverError(message);
  }
}

// Where this start of the run ends: run.end_time, or the last step of --max-steps if that comes first.
ProgressTarget progress_target(const RunContext& context) {
  const Simulation& simulation = *context.simulation;
  ProgressTarget target{context.config.run.end_time, simulation.dem().particles().size(),
                        std::llround(simulation.step_length() / context.config.run.time_step)};
  if (context.options.max_steps > 0)
    target.end_time =
        std::min(target.end_time, simulation.time() + double(context.options.max_steps) * simulation.step_length());
  return target;
}

// The run once run.log is open: steps 2-5 of run_case; `particles` is a fresh run's bed.
int run_with_journal(RunContext& context, std::optional<dem::Particles> particles) {
  const casefile::CaseConfig& config = context.config;
  const RunOptions& options = context.options;
  // 2. The simulation, fresh or from the checkpoint; then the banner and the resume's notes.
  std::vector<std::string> warnings;
  if (options.resume) resume_simulation(context, warnings);
  else context.simulation = std::make_unique<Simulation>(config, std::move(*particles));
  Simulation& simulation = *context.simulation;
  check_particle_probe_ids(config, simulation.dem().particles());
  context.journal->banner(context.provenance, {options.resume, simulation.time(), simulation.dem().step_count()});
  if (!options.taken_over_lock.empty())
    warnings.push_back("took over the output folder's stale lock of " + options.taken_over_lock);
  for (const std::string& warning : warnings) context.journal->warning(warning);
  for (const std::string& note : casefile::case_notes(config)) {
    if (!options.quiet) std::fprintf(stderr, "note: %s\n", note.c_str());
    context.journal->note(note);
  }

  // 3. The output schedule: the logs every step, the probes, then snapshots, gas frames and checkpoints.
  open_run_logs(context);
  start_eruption_monitor(context);
  io::XdmfSeries particle_index(context.out / "particles.xmf");
  io::XdmfSeries gas_index(context.out / "gas.xmf", io::XdmfSeries::Content::gas_frames);
  OutputSchedule schedule;
  schedule.add(step_log_writer(context));
  schedule.add(probe_writer(context));
  schedule.add(snapshot_writer(context, particle_index));
  schedule.add(gas_frame_writer(context, gas_index));
  schedule.add(checkpoint_writer(context));
  const double h = simulation.step_length();
  // The stop handlers have been in place since the command began (app/main.cpp): a signal
  // during the set-up above stops the loop before its first step, with the outputs of a stop.
  schedule.start(options.resume, simulation.time(), h);

  // 4. The time loop: step, report progress, write what is due, until a stop reason holds.
  const auto n_steps = std::int64_t(std::llround(config.run.end_time / h));
  context.start_loop_steps = context.loop_steps();
  context.progress = std::make_unique<ProgressReport>(*context.journal, !options.quiet && !isatty(fileno(stderr)),
                                                      progress_target(context), simulation.time());
  ProgressLine progress_line(options.quiet, config.run.end_time, simulation.dem().particles().size());
  PhaseSeconds seconds;
  const auto wall_start = std::chrono::steady_clock::now();
  std::optional<StopReason> reason;
  while (!(reason = stop_reason(context, n_steps))) {
    const LoopStepReport report = checked_step(context, progress_line);
    seconds.add(report);
    progress_line.update(simulation.time(), simulation.dem().step_count());
    context.progress->update(simulation.time(), context.steps_since_start());
    schedule.after_step(report, simulation.time(), h);
  }
  progress_line.finish();

  // 5. The end: the logs flushed, final.h5, averages.h5, the checkpoint; the stop reason and summary.
  schedule.finish();
  const double wall_seconds = seconds_since(wall_start);
  context.journal->stop(reason->text);
  print_summary(context, seconds,
                {status_of(reason->kind), reason->kind == StopReason::Kind::finished_by_eruptions,
                 context.steps_since_start(), wall_seconds, schedule.output_seconds()});
  return reason->kind == StopReason::Kind::stopped_by_signal ? 130 : 0;
}

}  // namespace

int run_case(const casefile::CaseConfig& config, const RunOptions& options) {
  // 0. A fresh run's bed first: one the case cannot use (a saved bed of another domain, a bad particle
  //    file) is refused before anything is written.
  std::optional<dem::Particles> particles;
  if (!options.resume) particles = initial_particles(config);
  // 1. The output folder, the provenance every file carries, and run.log.
  RunContext context{config, options, options.output_directory, {}, nullptr, {}, {}, nullptr, nullptr, nullptr, 0};
  std::filesystem::create_directories(context.out);
  context.provenance = {config.resolved_text, config.source_path, options.threads, options.command_line};
  context.journal = std::make_unique<RunJournal>(context.out / "run.log");
  try {
    return run_with_journal(context, std::move(particles));
  } catch (const SolverError&) {
    throw;  // run.log has it from checked_step, with what became of the checkpoint
  } catch (const std::exception& error) {
    // A failed output (a full disk, a file-size limit) or resume: run.log says why the run ended.
    context.journal->stop(std::string("error: ") + error.what());
    throw;
  }
}

}  // namespace freeboard::run
