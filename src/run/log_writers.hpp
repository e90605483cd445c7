// The CSV logs of a run as writers (run/output_schedule.hpp): flow_steps.csv (one row per gas step),
// bubbles.csv and bed_surface.csv (one frame per bubble step, analyse/bubble_log.hpp) and
// tracer_budget.csv (one row per tracer at each snapshot, written by the snapshot writer).
//
// The columns of each log are declared once here (io/column_table.hpp): header and rows come from the
// same list. Opened fresh, or on a resume cut back to the checkpoint's step (run/run_log.hpp).
#pragma once

#include "io/column_table.hpp"
#include "run/output_schedule.hpp"
#include "run/run_context.hpp"

namespace freeboard::run {

// flow_steps.csv: the gas step's iterations and residuals, wall times of DEM, coupling and gas [s],
// and the tracer integrator's statistics (zero without tracers).
inline constexpr io::LogColumn flow_step_columns[] = {{"step", io::ColumnKind::integer},
                                                      {"time_s", io::ColumnKind::time},
                                                      {"outer_iterations", io::ColumnKind::integer},
                                                      {"mass_residual", io::ColumnKind::scientific},
                                                      {"momentum_residual", io::ColumnKind::scientific},
                                                      {"final_mass_residual", io::ColumnKind::scientific},
                                                      {"courant_number", io::ColumnKind::scientific},
                                                      {"linear_iterations", io::ColumnKind::integer},
                                                      {"dem_s", io::ColumnKind::scientific},
                                                      {"coupling_s", io::ColumnKind::scientific},
                                                      {"gas_s", io::ColumnKind::scientific},
                                                      {"tracer_sub_steps", io::ColumnKind::integer},
                                                      {"tracer_rhs_evaluations", io::ColumnKind::integer},
                                                      {"tracer_linear_iterations", io::ColumnKind::integer},
                                                      {"tracer_courant_number", io::ColumnKind::scientific},
                                                      {"tracer_carrier_drift", io::ColumnKind::scientific},
                                                      {"tracer_smallest_mass_fraction", io::ColumnKind::exact},
                                                      {"tracer_largest_mass_fraction", io::ColumnKind::exact},
                                                      {"tracer_s", io::ColumnKind::scientific}};

// tracer_budget.csv: the mass of each tracer in the domain, injected and out through the outlet [kg].
inline constexpr io::LogColumn tracer_budget_columns[] = {{"time_s", io::ColumnKind::time},
                                                          {"tracer", io::ColumnKind::text},
                                                          {"in_domain_kg", io::ColumnKind::exact},
                                                          {"injected_kg", io::ColumnKind::exact},
                                                          {"outflow_kg", io::ColumnKind::exact}};

// Opens the logs the model of `context` has.
void open_run_logs(RunContext& context);
// Every step: the bubble frame and the flow step of the report, if any.
OutputWriter step_log_writer(RunContext& context);
// One tracer_budget.csv row per tracer at the current time, flushed.
void append_tracer_budget(RunContext& context);

}  // namespace freeboard::run
