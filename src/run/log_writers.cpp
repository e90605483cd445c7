#include "run/log_writers.hpp"

#include "analyse/bubble_log.hpp"

namespace freeboard::run {

void open_run_logs(RunContext& context) {
  const Simulation& simulation = *context.simulation;
  const std::optional<LogResume> resume =
      context.options.resume ? std::optional<LogResume>(LogResume{context.loop.time, simulation.step_length()})
                             : std::nullopt;
  RunLogs& logs = context.logs;
  if (simulation.has_bubble_tracker()) {
    logs.bubbles = CsvLog(context.out / "bubbles.csv", analyse::bubbles_log_columns, resume);
    logs.bed_surface = CsvLog(context.out / "bed_surface.csv", analyse::bed_surface_log_columns, resume);
  }
  if (simulation.has_gas()) logs.flow_steps = CsvLog(context.out / "flow_steps.csv", flow_step_columns, resume);
  if (simulation.has_tracers())
    logs.tracer_budget = CsvLog(context.out / "tracer_budget.csv", tracer_budget_columns, resume);
}

namespace {

void append_flow_step(CsvLog& log, std::int64_t step, double time, const LoopStepReport& step_report) {
  const CoupledStepReport& report = *step_report.coupled;
  const scalar::TracerStepReport tracers = step_report.tracers.value_or(scalar::TracerStepReport{});
  log.append({double(step), time, double(report.flow.outer_iterations), report.flow.mass_residual,
              report.flow.momentum_residual, report.flow.final_mass_residual, report.flow.courant_number,
              double(report.flow.linear_iterations), report.dem_seconds, report.coupling_seconds, report.gas_seconds,
              double(tracers.n_sub_steps),
              double(tracers.n_explicit_rhs_evaluations + tracers.n_implicit_rhs_evaluations),
              double(tracers.n_linear_iterations), tracers.largest_courant_number, tracers.carrier_density_drift,
              tracers.smallest_mass_fraction, tracers.largest_mass_fraction, step_report.tracer_seconds});
}

}  // namespace

OutputWriter step_log_writer(RunContext& context) {
  OutputWriter writer;
  writer.name = "step_logs";
  writer.cadence.kind = Cadence::Kind::every_step;
  writer.is_timed = false;
  writer.write = [&context](const LoopStepReport& report) {
    if (report.bubbles)
      analyse::append_bubble_frame(context.logs.bubbles.stream(), context.logs.bed_surface.stream(), *report.bubbles);
    if (report.coupled)
      append_flow_step(context.logs.flow_steps, context.loop_steps(), context.simulation->time(), report);
  };
  writer.write_at_end = [&context] { context.logs.flush(); };
  return writer;
}

void append_tracer_budget(RunContext& context) {
  const scalar::TracerTransport& tracers = context.simulation->tracers();
  for (int k = 0; k < tracers.n_tracers(); ++k) {
    const scalar::TracerBudget budget = tracers.budget(k);
    context.logs.tracer_budget.append({context.simulation->time(), std::string_view(tracers.names()[k]),
                                       budget.in_domain, budget.injected, budget.outflow});
  }
  context.logs.tracer_budget.flush();
}

}  // namespace freeboard::run
