// The probe writer (run/output_schedule.hpp), for cases with [[particle_probe]] or [[point_probe]]
// entries: traces of chosen particles in probe_particles.csv and of the gas at chosen points in
// probe_points.csv, one row per probe at t = 0 and after every step that reaches the next multiple of
// probes.interval (every step for 0, or for an interval below the step).
//
// A particle row: the particle found by id (slots change on a re-sort, ids never do), its position
// [m], velocity [m/s], angular velocity [rad/s] and force [N]: the force of the last force evaluation
// of the step, the gas forcing and the contacts without gravity (zero before the first step).
// A point row: the values of the gas cell holding the point, not interpolated: its indices, pressure
// p [Pa], the interstitial gas velocity at the cell centre [m/s] (the mean of the two faces along each
// axis, as /gas/interstitial_velocity of a snapshot, flow/cell_centred_velocity.hpp), void fraction
// [-] and, one column tracer_<name> per tracer, its mass fraction [-]. A point on a face between cells
// belongs to the upper cell, one on the domain's upper boundary to the last cell.
//
// Every number is written with 17 significant digits, so a trace reads back as the run's values. The
// logs are CsvLogs (run/csv_log.hpp): flushed with the others at every snapshot and before every
// checkpoint, and cut back to the checkpoint's step on a resume. The cadence is next_multiple, which
// needs no counter in the checkpoint, so a case without probes writes a checkpoint without one.
#pragma once

#include "io/column_table.hpp"
#include "run/output_schedule.hpp"
#include "run/run_context.hpp"

namespace freeboard::run {

inline constexpr io::LogColumn particle_probe_columns[] = {{"time_s", io::ColumnKind::time},
                                                           {"step", io::ColumnKind::integer},
                                                           {"id", io::ColumnKind::integer},
                                                           {"position_x_m", io::ColumnKind::exact},
                                                           {"position_y_m", io::ColumnKind::exact},
                                                           {"position_z_m", io::ColumnKind::exact},
                                                           {"velocity_x_m_per_s", io::ColumnKind::exact},
                                                           {"velocity_y_m_per_s", io::ColumnKind::exact},
                                                           {"velocity_z_m_per_s", io::ColumnKind::exact},
                                                           {"angular_velocity_x_rad_per_s", io::ColumnKind::exact},
                                                           {"angular_velocity_y_rad_per_s", io::ColumnKind::exact},
                                                           {"angular_velocity_z_rad_per_s", io::ColumnKind::exact},
                                                           {"force_x_n", io::ColumnKind::exact},
                                                           {"force_y_n", io::ColumnKind::exact},
                                                           {"force_z_n", io::ColumnKind::exact}};

// The columns of probe_points.csv before the tracers' own.
inline constexpr io::LogColumn point_probe_columns[] = {{"time_s", io::ColumnKind::time},
                                                        {"step", io::ColumnKind::integer},
                                                        {"point", io::ColumnKind::text},
                                                        {"cell_i", io::ColumnKind::integer},
                                                        {"cell_j", io::ColumnKind::integer},
                                                        {"cell_k", io::ColumnKind::integer},
                                                        {"pressure_pa", io::ColumnKind::exact},
                                                        {"gas_velocity_x_m_per_s", io::ColumnKind::exact},
                                                        {"gas_velocity_y_m_per_s", io::ColumnKind::exact},
                                                        {"gas_velocity_z_m_per_s", io::ColumnKind::exact},
                                                        {"void_fraction", io::ColumnKind::exact}};

// The gas cell holding `position` [m] on `grid`, clamped into the grid.
Index3 probe_cell(const StaggeredGrid& grid, const Vec3& position);

// Throws CaseError naming the [[particle_probe]] entry when its id is not among `particles` (a bed read
// from particles.initial_bed, whose ids the case check cannot know); call before any output.
void check_particle_probe_ids(const casefile::CaseConfig& config, const dem::Particles& particles);

// Opens the probe logs of the case (fresh, or cut back on a resume) and returns their writer; a case
// without probes gets a writer that never writes.
OutputWriter probe_writer(RunContext& context);

}  // namespace freeboard::run
