// vortex_tables: see vortex_tables.hpp.
#include "analyse/vortex_tables.hpp"

#include <functional>

namespace freeboard::analyse {

namespace {

using io::ColumnKind;

// One column's name, unit and kind.
struct ColumnSpec {
  const char* name;
  const char* unit;
  ColumnKind kind;
};

// The table of `specs` filled row by row: `row(k)` for k < n_rows gives one value per column, in order.
io::ColumnTable build(const std::vector<ColumnSpec>& specs, std::size_t n_rows,
                      const std::function<std::vector<double>(std::size_t)>& row) {
  io::ColumnTable table;
  for (const ColumnSpec& spec : specs) table.columns.push_back({spec.name, spec.unit, spec.kind, {}, {}});
  for (std::size_t k = 0; k < n_rows; ++k) {
    const std::vector<double> values = row(k);
    for (std::size_t c = 0; c < specs.size(); ++c) table.columns[c].values.push_back(values[c]);
  }
  return table;
}

}  // namespace

io::ColumnTable vortex_core_table(const std::vector<diagnostics::VortexFrame>& frames) {
  struct Row {
    double time;
    int track;
    const diagnostics::VortexCore* core;
  };
  std::vector<Row> rows;
  for (const diagnostics::VortexFrame& frame : frames)
    for (std::size_t c = 0; c < frame.cores.size(); ++c)
      rows.push_back({frame.time, frame.track_ids[c], &frame.cores[c]});
  return build({{"time_s", "s", ColumnKind::time},
                {"track", "1", ColumnKind::integer},
                {"sense", "1", ColumnKind::integer},
                {"n_cells", "1", ColumnKind::integer},
                {"area_m2", "m^2", ColumnKind::real},
                {"equivalent_radius_m", "m", ColumnKind::real},
                {"centre_x_m", "m", ColumnKind::real},
                {"centre_y_m", "m", ColumnKind::real},
                {"velocity_x_m_per_s", "m/s", ColumnKind::real},
                {"velocity_y_m_per_s", "m/s", ColumnKind::real},
                {"circulation_m2_per_s", "m^2/s", ColumnKind::real},
                {"peak_gamma1", "1", ColumnKind::real},
                {"swirling_fraction", "1", ColumnKind::real},
                {"peak_swirling_strength_per_s", "1/s", ColumnKind::real}},
               rows.size(), [&](std::size_t k) {
                 const diagnostics::VortexCore& core = *rows[k].core;
                 return std::vector<double>{rows[k].time,
                                            double(rows[k].track),
                                            double(core.sense),
                                            double(core.n_cells),
                                            core.area,
                                            core.equivalent_radius,
                                            core.centre[0],
                                            core.centre[1],
                                            core.velocity[0],
                                            core.velocity[1],
                                            core.circulation,
                                            core.peak_gamma1,
                                            core.swirling_fraction,
                                            core.peak_swirling_strength};
               });
}

io::ColumnTable vortex_track_table(const std::vector<diagnostics::VortexTrack>& tracks) {
  return build({{"track", "1", ColumnKind::integer},
                {"sense", "1", ColumnKind::integer},
                {"n_frames", "1", ColumnKind::integer},
                {"birth_time_s", "s", ColumnKind::time},
                {"death_time_s", "s", ColumnKind::time},
                {"is_open", "1", ColumnKind::integer},
                {"mean_circulation_m2_per_s", "m^2/s", ColumnKind::real},
                {"start_x_m", "m", ColumnKind::real},
                {"start_y_m", "m", ColumnKind::real},
                {"end_x_m", "m", ColumnKind::real},
                {"end_y_m", "m", ColumnKind::real}},
               tracks.size(), [&](std::size_t k) {
                 const diagnostics::VortexTrack& track = tracks[k];
                 const diagnostics::PlaneVector& start = track.states.front().centre;
                 const diagnostics::PlaneVector& end = track.states.back().centre;
                 return std::vector<double>{double(track.id),
                                            double(track.sense),
                                            double(track.times.size()),
                                            track.times.front(),
                                            track.times.back(),
                                            track.is_open ? 1.0 : 0.0,
                                            diagnostics::mean_circulation(track),
                                            start[0],
                                            start[1],
                                            end[0],
                                            end[1]};
               });
}

io::ColumnTable vortex_pair_table(const std::vector<diagnostics::VortexPairRecord>& records) {
  return build({{"pair", "1", ColumnKind::integer},
                {"left_track", "1", ColumnKind::integer},
                {"right_track", "1", ColumnKind::integer},
                {"n_frames", "1", ColumnKind::integer},
                {"first_time_s", "s", ColumnKind::time},
                {"last_time_s", "s", ColumnKind::time},
                {"separation_first_m", "m", ColumnKind::real},
                {"separation_last_m", "m", ColumnKind::real},
                {"midpoint_x_first_m", "m", ColumnKind::real},
                {"midpoint_y_first_m", "m", ColumnKind::real},
                {"midpoint_x_last_m", "m", ColumnKind::real},
                {"midpoint_y_last_m", "m", ColumnKind::real},
                {"separation_rate_m_per_s", "m/s", ColumnKind::real},
                {"midpoint_velocity_x_m_per_s", "m/s", ColumnKind::real},
                {"midpoint_velocity_y_m_per_s", "m/s", ColumnKind::real}},
               records.size(), [&](std::size_t k) {
                 const diagnostics::VortexPairRecord& record = records[k];
                 const diagnostics::PlaneVector velocity = diagnostics::midpoint_velocity(record);
                 const std::size_t last = record.n_frames() - 1;
                 return std::vector<double>{double(record.id),
                                            double(record.left_track),
                                            double(record.right_track),
                                            double(record.times.size()),
                                            record.times.front(),
                                            record.times.back(),
                                            record.separation(0),
                                            record.separation(last),
                                            record.midpoint(0)[0],
                                            record.midpoint(0)[1],
                                            record.midpoint(last)[0],
                                            record.midpoint(last)[1],
                                            diagnostics::separation_rate(record),
                                            velocity[0],
                                            velocity[1]};
               });
}

io::ColumnTable eruption_vortex_table(const std::vector<diagnostics::EruptionVortexMatch>& matches,
                                      const std::vector<diagnostics::EruptionEvent>& events) {
  io::ColumnTable table = build({{"eruption", "1", ColumnKind::integer},
                                 {"track", "1", ColumnKind::integer},
                                 {"eruption_time_s", "s", ColumnKind::time},
                                 {"apex_x_m", "m", ColumnKind::real},
                                 {"bubble_diameter_m", "m", ColumnKind::real},
                                 {"window_start_s", "s", ColumnKind::time},
                                 {"window_end_s", "s", ColumnKind::time},
                                 {"window_complete", "1", ColumnKind::integer},
                                 {"toroidal_pair", "1", ColumnKind::integer},
                                 {"pair", "1", ColumnKind::integer},
                                 {"delay_s", "s", ColumnKind::time},
                                 {"axis_offset_m", "m", ColumnKind::real},
                                 {"height_difference_m", "m", ColumnKind::real},
                                 {"n_frames", "1", ColumnKind::integer},
                                 {"wall_phase_duration_s", "s", ColumnKind::real},
                                 {"separation_rate_m_per_s", "m/s", ColumnKind::real},
                                 {"upward_phase_duration_s", "s", ColumnKind::real},
                                 {"pair_rise_velocity_m_per_s", "m/s", ColumnKind::real},
                                 {"left_circulation_m2_per_s", "m^2/s", ColumnKind::real},
                                 {"right_circulation_m2_per_s", "m^2/s", ColumnKind::real}},
                                matches.size(), [&](std::size_t k) {
                                  const diagnostics::EruptionVortexMatch& match = matches[k];
                                  const diagnostics::EruptionEvent& event = events[match.eruption];
                                  return std::vector<double>{double(match.eruption),
                                                             double(event.track_id),
                                                             event.eruption_time,
                                                             event.apex_x,
                                                             event.bubble_diameter,
                                                             match.window_start,
                                                             match.window_end,
                                                             match.is_window_complete ? 1.0 : 0.0,
                                                             match.has_signature() ? 1.0 : 0.0,
                                                             double(match.pair),
                                                             match.delay,
                                                             match.axis_offset,
                                                             match.height_difference,
                                                             double(match.n_frames),
                                                             match.wall_phase_duration,
                                                             match.separation_rate,
                                                             match.upward_phase_duration,
                                                             match.rise_velocity,
                                                             match.left_circulation,
                                                             match.right_circulation};
                                });
  io::TableColumn status{"status", "1", ColumnKind::text, {}, {}};
  for (const diagnostics::EruptionVortexMatch& match : matches) status.texts.emplace_back(name(match.status));
  table.columns.push_back(std::move(status));
  return table;
}

}  // namespace freeboard::analyse
