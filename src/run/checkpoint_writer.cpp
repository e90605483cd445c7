#include "run/checkpoint_writer.hpp"

#include "analyse/eruption_table.hpp"
#include "run/run_checkpoint.hpp"

namespace freeboard::run {

namespace {

void write_checkpoint(RunContext& context) {
  const dem::DemSolver& dem = context.simulation->dem();
  io::TimeLoopState& loop = context.loop;
  loop.time = dem.time();
  loop.step = dem.step_count();
  loop.n_steps_since_sort = dem.steps_since_sort();
  loop.counters["forces_are_current"] = dem.forces_are_current() ? 1 : 0;
  write_run_checkpoint(context.checkpoint_path(), *context.simulation, loop, context.provenance);
  if (context.eruptions) analyse::write_eruption_files(context.out, context.eruptions->report(), context.provenance);
  if (context.progress) context.progress->report(context.simulation->time(), context.steps_since_start());
}

}  // namespace

OutputWriter checkpoint_writer(RunContext& context) {
  OutputWriter writer;
  writer.name = "checkpoints";
  writer.cadence = {Cadence::Kind::nth_multiple, context.config.output.checkpoint_interval,
                    &context.loop.counters["checkpoints"], 1, 0.0};
  writer.write = [&context](const LoopStepReport&) {
    context.logs.flush();
    write_checkpoint(context);
  };
  writer.write_at_end = [&context] { write_checkpoint(context); };
  return writer;
}

}  // namespace freeboard::run
