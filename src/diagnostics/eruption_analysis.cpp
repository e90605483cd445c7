// EruptionAnalysis: see eruption_analysis.hpp.
#include "diagnostics/eruption_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "diagnostics/bubbles.hpp"
#include "diagnostics/connected_regions.hpp"
#include "diagnostics/sampling_line_flux.hpp"
#include "diagnostics/tracer_pocket.hpp"

namespace freeboard::diagnostics {

EruptionAnalysis::EruptionAnalysis(const EruptionSettings& settings, double particle_diameter)
    : m_settings(settings), m_particle_diameter(particle_diameter) {}

void EruptionAnalysis::add_frame(const StaggeredGrid& grid, const flow::FlowState& gas, const CellField& tracer,
                                 const std::vector<double>& particle_velocity) {
  const double time = gas.time;
  check_frame(grid, time);
  // 1. The surface, its velocity and the flux through the sampling line.
  const std::vector<double> surface = record_frame(grid, gas, tracer, particle_velocity);
  // 2. Pocket tests after t_e, up to the cap of tau_2.
  test_pockets(grid, tracer, time);
  // 3. Windows that have closed.
  for (OpenEruption& eruption : m_open)
    if (time >= eruption.cap_time) close_eruption(eruption, true);
  std::erase_if(m_open, [&](const OpenEruption& eruption) { return time >= eruption.cap_time; });
  // 4. Bubbles, their domes and their eruptions.
  find_eruptions(grid, gas, tracer, surface);
  drop_old_frames();
}

void EruptionAnalysis::check_frame(const StaggeredGrid& grid, double time) {
  if (m_n_frames == 0) {
    m_grid = grid;
    // The largest bubble the domain can hold, rising at the floor velocity, sets how far back a window reaches.
    const double largest_diameter =
        std::sqrt(4.0 * grid.length_along(Axis::x) * grid.length_along(Axis::y) / std::numbers::pi);
    m_longest_pre_window = m_settings.pre_window * largest_diameter / m_settings.minimum_rise_velocity;
  }
  FREEBOARD_CHECK(grid.n_cells == m_grid.n_cells, CaseError,
                  "eruptions: the frame at t = " << time << " s has another grid than the first frame");
  FREEBOARD_CHECK(m_history.empty() || time > m_history.back().time, CaseError,
                  "eruptions: the frame at t = " << time << " s does not come after the frame at t = "
                                                 << m_history.back().time << " s");
}

std::vector<double> EruptionAnalysis::record_frame(const StaggeredGrid& grid, const flow::FlowState& gas,
                                                   const CellField& tracer,
                                                   const std::vector<double>& particle_velocity) {
  const double time = gas.time;
  const std::vector<double> surface =
      bed_surface_heights(grid, gas.void_fraction, 1.0 - m_settings.surface_solids_fraction);
  std::vector<double> surface_velocities(surface.size(), 0.0);
  if (!m_history.empty()) {
    const double interval = time - m_history.back().time;
    for (std::size_t i = 0; i < surface.size(); ++i)
      surface_velocities[i] = (surface[i] - m_previous_surface[i]) / interval;
  }
  // The solids a dome shell can be made of, and the flux through the sampling line, which moves with
  // the surface's solids where the frame has their velocity (dome_shell.hpp) and at dy_s/dt elsewhere.
  std::optional<SolidsColumns> solids;
  std::vector<double> line_velocities = surface_velocities;
  if (!particle_velocity.empty()) {
    solids = solids_columns(grid, gas.void_fraction, particle_velocity, m_settings.surface_solids_fraction);
    const std::vector<double> material = surface_solids_velocities(grid, *solids, surface);
    for (std::size_t i = 0; i < line_velocities.size(); ++i)
      if (std::isfinite(material[i])) line_velocities[i] = material[i];
  }
  if (m_n_frames == 0) m_first_frame_time = time;
  m_history.push_back({time, surface, surface_velocities,
                       upward_tracer_flux(grid, gas, tracer, surface, line_velocities, m_settings.sampling_height),
                       std::move(solids)});
  m_previous_surface = surface;
  ++m_n_frames;
  return surface;
}

void EruptionAnalysis::test_pockets(const StaggeredGrid& grid, const CellField& tracer, double time) {
  for (OpenEruption& eruption : m_open) {
    const EruptionEvent& event = eruption.event;
    if (time <= event.eruption_time || time > eruption.cap_time) continue;
    const PocketFrame dome{event.apex_x, event.apex_height, event.half_width};
    eruption.pockets.emplace_back(time, has_tracer_pocket(grid, tracer, event.tracer_threshold, dome, m_settings));
  }
}

void EruptionAnalysis::find_eruptions(const StaggeredGrid& grid, const flow::FlowState& gas, const CellField& tracer,
                                      const std::vector<double>& surface) {
  const double time = gas.time;
  const std::vector<CellRegion> regions = connected_regions(grid, gas.void_fraction, m_settings.void_threshold);
  const std::vector<int> labels = region_labels(grid, regions);
  std::vector<const CellRegion*> closed;
  std::vector<Bubble> bubbles;
  for (const CellRegion& region : regions)
    if (!region.reaches_top) {
      closed.push_back(&region);
      bubbles.push_back(bubble_of(grid, region));
    }
  const std::vector<int> track_ids = m_tracker.add_frame(time, bubbles);
  mark_reclosings(closed, track_ids, time);

  // A bubble of the previous frame whose track ended and whose cells now lie in the freeboard has connected to it.
  for (const ClosedBubble& previous : m_previous_bubbles) {
    if (m_tracker.tracks()[std::size_t(previous.track_id)].is_open || m_erupted_tracks.count(previous.track_id))
      continue;
    const bool is_connected = std::any_of(previous.cells.begin(), previous.cells.end(), [&](const Index3& cell) {
      const int label = labels[std::size_t(grid.linear_index(cell))];
      return label >= 0 && regions[std::size_t(label)].reaches_top;
    });
    if (is_connected) consider_eruption(previous, EruptionCause::connected, time);
  }
  std::vector<ClosedBubble> current;
  for (std::size_t b = 0; b < closed.size(); ++b) {
    ClosedBubble bubble{track_ids[b], closed[b]->cells,
                        measure_dome(grid, gas.void_fraction, m_settings.void_threshold, closed[b]->cells, surface),
                        0.0};
    for (const Index3& cell : bubble.cells) bubble.largest_tracer = std::max(bubble.largest_tracer, tracer(cell));
    if (bubble.dome.minimum_thickness <= m_settings.eruption_thickness * m_particle_diameter &&
        !m_erupted_tracks.count(bubble.track_id))
      consider_eruption(bubble, EruptionCause::thin_dome, time);
    current.push_back(std::move(bubble));
  }
  m_previous_bubbles = std::move(current);
}

void EruptionAnalysis::consider_eruption(const ClosedBubble& bubble, EruptionCause cause, double time) {
  // Grid-scale voids: left unmarked, so that one which grows into a bubble can still erupt.
  if (bubble.cells.size() < std::size_t(m_settings.minimum_bubble_cells)) return;
  open_eruption(bubble, cause, time);
}

void EruptionAnalysis::mark_reclosings(const std::vector<const CellRegion*>& closed, const std::vector<int>& track_ids,
                                       double time) {
  std::erase_if(m_recent, [&](const RecentEruption& recent) { return time >= recent.window_end; });
  if (m_recent.empty()) return;
  for (std::size_t b = 0; b < closed.size(); ++b) {
    if (m_tracker.tracks()[std::size_t(track_ids[b])].times.size() != 1) continue;  // born in an earlier frame
    const bool is_reclosing = std::any_of(m_recent.begin(), m_recent.end(), [&](const RecentEruption& recent) {
      return std::any_of(closed[b]->cells.begin(), closed[b]->cells.end(), [&](const Index3& cell) {
        return std::binary_search(recent.cells.begin(), recent.cells.end(), m_grid.linear_index(cell));
      });
    });
    if (is_reclosing) m_erupted_tracks.insert(track_ids[b]);
  }
}

void EruptionAnalysis::open_eruption(const ClosedBubble& bubble, EruptionCause cause, double time) {
  m_erupted_tracks.insert(bubble.track_id);
  const BubbleTrack& track = m_tracker.tracks()[std::size_t(bubble.track_id)];
  OpenEruption eruption;
  EruptionEvent& event = eruption.event;
  event.track_id = bubble.track_id;
  event.eruption_time = time;
  event.cause = cause;
  event.apex_x = bubble.dome.apex_x;
  event.apex_height = bubble.dome.apex_height;
  event.half_width = bubble.dome.half_width;
  event.minimum_thickness = bubble.dome.minimum_thickness;
  for (const Bubble& state : track.states)
    event.bubble_diameter += state.equivalent_diameter / double(track.states.size());
  event.rise_velocity = rise_velocity(track);
  event.track_frames = int(track.states.size());
  const double rise_time = event.bubble_diameter / std::max(event.rise_velocity, m_settings.minimum_rise_velocity);
  event.pre_window = m_settings.pre_window * rise_time;
  event.tracer_threshold = m_settings.tracer_threshold * bubble.largest_tracer;
  eruption.apex_column = bubble.dome.apex_column;
  eruption.shell = dome_shell(m_grid, bubble.dome, m_settings.central_band);
  eruption.cap_time = time + m_settings.post_window_cap * rise_time;
  m_open.push_back(std::move(eruption));
  RecentEruption recent{time + m_settings.reclosing_time * rise_time, {}};
  for (const Index3& cell : bubble.cells) recent.cells.push_back(m_grid.linear_index(cell));
  std::sort(recent.cells.begin(), recent.cells.end());
  m_recent.push_back(std::move(recent));
}

void EruptionAnalysis::close_eruption(OpenEruption& eruption, bool is_complete) {
  EruptionEvent& event = eruption.event;
  const double eruption_time = event.eruption_time, start = eruption_time - event.pre_window;
  // 1. The xi-interval of each column and its weight in the totals.
  const ColumnSpans columns = column_spans(event);
  // 2. The release rate over each frame interval of the window, and the total release.
  const std::vector<ReleaseInterval> intervals = release_intervals(columns, start, eruption.cap_time);
  double total = 0.0;
  for (const ReleaseInterval& interval : intervals) total += interval.rate * (interval.to - interval.from);
  // 3. tau_2: the end of the first interval after t_e by which the release fraction has crossed.
  double window_end = intervals.empty() ? eruption_time : std::max(eruption_time, intervals.back().to);
  double crossed = 0.0;
  for (const ReleaseInterval& interval : intervals) {
    crossed += interval.rate * (interval.to - interval.from);
    if (interval.to > eruption_time && total > 0.0 && crossed >= m_settings.release_fraction * total) {
      window_end = interval.to;
      break;
    }
  }
  event.post_window = window_end - eruption_time;
  // Complete only when the frames cover the whole window: not when they ended inside it, nor when
  // they began inside tau_1 (a run resumed from a compact checkpoint without its earlier frames,
  // io/compact_checkpoint.hpp), which would leave F_pre and the profile before t_e short.
  event.is_window_complete = is_complete && start >= m_first_frame_time;
  // 4. q before and after t_e per column, and the frame of the largest release rate.
  const ReleaseInterval* peak = release_profile(intervals, columns, eruption_time, window_end, event.profile);
  // 5. The dome's kinematics and the features that classify the release.
  DomeKinematics kinematics;
  if (peak) kinematics.apex_velocity_at_peak_release = apex_velocity_at(m_history[peak->frame], eruption);
  for (const auto& [time, has_pocket] : eruption.pockets)
    if (time <= window_end && has_pocket) kinematics.has_pocket = true;
  event.features = release_features(event.profile, kinematics, m_settings);
  event.release_class = classify_release(event.features, m_settings);
  m_events.push_back(event);
}

EruptionAnalysis::ColumnSpans EruptionAnalysis::column_spans(const EruptionEvent& event) const {
  const double outer = m_settings.side_band_outer;
  const int nx = m_grid.n_cells[0];
  const double column_width = m_grid.spacing[0], x_origin = m_grid.origin[0];
  const std::size_t n_columns = m_grid.n_cells[0];
  ColumnSpans columns{std::vector<double>(n_columns), std::vector<double>(n_columns), std::vector<double>(n_columns)};
  for (int i = 0; i < nx; ++i) {
    const std::size_t c = std::size_t(i);
    columns.xi_low[c] = (x_origin + i * column_width - event.apex_x) / event.half_width;
    columns.xi_high[c] = (x_origin + (i + 1) * column_width - event.apex_x) / event.half_width;
    columns.weight[c] = std::max(0.0, std::min(outer, columns.xi_high[c]) - std::max(-outer, columns.xi_low[c]));
  }
  return columns;
}

std::vector<EruptionAnalysis::ReleaseInterval> EruptionAnalysis::release_intervals(const ColumnSpans& columns,
                                                                                   double start,
                                                                                   double cap_time) const {
  // Each frame's flux is held until the next frame; the last frame seen has no interval yet.
  const int nx = m_grid.n_cells[0];
  std::vector<ReleaseInterval> intervals;
  for (std::size_t k = 0; k + 1 < m_history.size(); ++k) {
    const double from = std::max(m_history[k].time, start), to = std::min(m_history[k + 1].time, cap_time);
    if (!(to > from)) continue;
    double rate = 0.0;
    for (int i = 0; i < nx; ++i) rate += m_history[k].upward_fluxes[std::size_t(i)] * columns.weight[std::size_t(i)];
    intervals.push_back({k, from, to, rate});
  }
  return intervals;
}

const EruptionAnalysis::ReleaseInterval* EruptionAnalysis::release_profile(
    const std::vector<ReleaseInterval>& intervals, const ColumnSpans& columns, double eruption_time, double window_end,
    ReleaseProfile& profile) const {
  const int nx = m_grid.n_cells[0];
  std::vector<ReleaseSegment> segments(columns.weight.size());
  for (int i = 0; i < nx; ++i)
    segments[std::size_t(i)] = {columns.xi_low[std::size_t(i)], columns.xi_high[std::size_t(i)], 0.0, 0.0};
  const ReleaseInterval* peak = nullptr;
  for (const ReleaseInterval& interval : intervals) {
    if (interval.from >= window_end) break;
    const std::vector<double>& fluxes = m_history[interval.frame].upward_fluxes;
    for (int i = 0; i < nx; ++i) {
      const double released = fluxes[std::size_t(i)] * (interval.to - interval.from);
      (interval.to <= eruption_time ? segments[std::size_t(i)].before : segments[std::size_t(i)].after) += released;
    }
    if (!peak || interval.rate > peak->rate) peak = &interval;
  }
  profile.segments = std::move(segments);
  return peak;
}

double EruptionAnalysis::apex_velocity_at(const FrameRecord& frame, OpenEruption& eruption) const {
  EruptionEvent& event = eruption.event;
  event.peak_release_time = frame.time;
  if (!frame.solids) {
    event.apex_velocity_source = ApexVelocitySource::surface_rate;
    return frame.surface_velocities[std::size_t(eruption.apex_column)];
  }
  const double dome_velocity = shell_vertical_velocity(m_grid, *frame.solids, eruption.shell);
  if (!std::isnan(dome_velocity)) {
    event.apex_velocity_source = ApexVelocitySource::dome_particles;
    return dome_velocity;
  }
  event.apex_velocity_source = ApexVelocitySource::surface_particles;
  return shell_surface_velocity(m_grid, *frame.solids, eruption.shell, frame.surface_heights);
}

void EruptionAnalysis::finish() {
  for (OpenEruption& eruption : m_open) close_eruption(eruption, false);
  m_open.clear();
}

void EruptionAnalysis::drop_old_frames() {
  double keep_from = m_history.back().time - m_longest_pre_window;
  for (const OpenEruption& eruption : m_open)
    keep_from = std::min(keep_from, eruption.event.eruption_time - eruption.event.pre_window);
  // The frame before keep_from holds its flux into the kept span.
  while (m_history.size() > 1 && m_history[1].time <= keep_from) m_history.pop_front();
}

std::vector<EruptionEvent> EruptionAnalysis::events() const {
  std::vector<EruptionEvent> events = m_events;
  std::stable_sort(events.begin(), events.end(),
                   [](const EruptionEvent& a, const EruptionEvent& b) { return a.eruption_time < b.eruption_time; });
  return events;
}

}  // namespace freeboard::diagnostics
