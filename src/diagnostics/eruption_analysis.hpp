// EruptionAnalysis: eruptions of bubbles at the bed surface and how each releases its tracer along
// the dome (docs/model.md §21), fed one frame at a time so that `freeboard analyse
// eruptions` (saved frames) and the run loop (on the fly, analyse/eruption_monitor.hpp) share one code path.
//
// Each frame (time, grid, void fraction, interstitial velocity, gas density, tracer mass fraction and,
// when the frame has it, the cell particle velocity):
//   1. the bed surface y_s(x), where 1 - eps first exceeds surface_solids_fraction from the top
//      (bubbles.hpp), and its velocity dy_s/dt from the previous frame (0 at the first);
//   2. the solids per column and row with their vertical momentum (dome_shell.hpp), kept for the
//      windows below, when the frame has the cell particle velocity; the upward tracer flux f_i through
//      the sampling line h_s cells above y_s (sampling_line_flux.hpp), the line moving with the
//      surface's solids where they are known and at dy_s/dt elsewhere;
//   3. the pocket test (tracer_pocket.hpp) for every eruption whose window is open after t_e;
//   4. the eruptions whose window has closed are finished: profile, features and class;
//   5. the bubbles (closed regions with eps > eps_b, connected_regions.hpp), tracked from frame to frame
//      (bubble_tracker.hpp), each with its dome (dome.hpp). A bubble erupts at t_e, the first frame in
//      which its dome is at most eruption_thickness x d_p thick while it is closed, or in which its
//      track ends and a cell it held in the previous frame now belongs to the region open to the
//      freeboard (the bubble connected to it). The pre-eruption dome (x_0, w, y_s(x_0)) is the one of
//      the last frame in which the bubble was closed. Not eruptions: voids of fewer than
//      minimum_bubble_cells cells, and the re-closing of an earlier eruption: a bubble whose track
//      begins after that eruption, less than reclosing_time x d_b/u_b (of that eruption) after it,
//      holding a cell of that bubble's last closed frame. In the run an opened dome's cavity shuts
//      for a frame or two and opens again, and the tracker then sees a new bubble in the old one's
//      place, however long the cavity then takes to re-open. A bubble tracked before that eruption was
//      a closed region of its own, and one born elsewhere rose into the dome's place: both erupt in
//      their own right. When the rule instead asked when and where (apex within w) the bubble
//      erupted, at eps_b = 0.7 a cavity whose track barely moved (u_b 0.011 m/s, floored at
//      minimum_rise_velocity: a window of 1.55 s) hid every later eruption of the 5.64 m/s run.
// Window: tau_1 = pre_window d_b/u_b before t_e; after t_e the frames are followed up to the cap
// post_window_cap d_b/u_b, and tau_2 ends at the first frame interval after t_e by which
// release_fraction of the window's tracer has crossed (the cap when nothing crosses). d_b is the
// track's mean equivalent diameter and u_b its fitted rise velocity, floored at minimum_rise_velocity.
// The flux is held from each frame to the next (left-endpoint rule), so t_e's own frame counts after
// t_e. q_i before and after t_e become the segments of a ReleaseProfile in xi = (x - x_0)/w.
// Dome kinematics, the apex velocity in the frame of the largest release rate: when that frame came
// with the cell particle velocity, the dome shell's mean vertical particle velocity (dome_shell.hpp: the
// central columns above the roof of the last closed frame, solids-volume weighted), source
// "dome-particles", or, when the shell holds no solids (the dome dispersed), the velocity of the
// surface's solids in the shell's columns, source "surface-particles"; for frames without it (gas frames written before it was stored), dy_s/dt at the
// apex column, source "surface-rate", which at and just after t_e reads the surface dropping to the
// bubble floor as a collapse. Pocket: any frame in (t_e, t_e + tau_2] with a pocket at c_th =
// tracer_threshold x max(c) in the bubble just before t_e. Frames older than every window still to come
// are dropped; a frame with particle velocities keeps 2 nx ny numbers for the shell (144 kB for the
// paper bed's 61 x 148 cells). Deliberately not here: files (analyse/eruption_table.hpp) and frequencies
// (release_frequencies.hpp).
#pragma once

#include <deque>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "diagnostics/bubble_tracker.hpp"
#include "diagnostics/connected_regions.hpp"
#include "diagnostics/dome.hpp"
#include "diagnostics/dome_shell.hpp"
#include "diagnostics/eruption_event.hpp"
#include "diagnostics/eruption_settings.hpp"
#include "flow/flow_state.hpp"

namespace freeboard::diagnostics {

class EruptionAnalysis {
 public:
  // `particle_diameter` d_p [m] scales the thin-dome criterion.
  EruptionAnalysis(const EruptionSettings& settings, double particle_diameter);

  // One frame at gas.time [s], later than the previous one: the void fraction, interstitial face
  // velocity and density of `gas` and the tracer mass fraction `tracer` at cell centres of `grid`, and
  // the cell particle velocity `particle_velocity` (particle_cell_velocity.hpp: 3 per interior cell,
  // x-fastest, m/s, NaN where no particle lies), empty for a frame without it.
  void add_frame(const StaggeredGrid& grid, const flow::FlowState& gas, const CellField& tracer,
                 const std::vector<double>& particle_velocity = {});
  // Finishes the eruptions whose window is still open with the frames seen (is_window_complete false).
  void finish();

  // The finished eruptions, in order of t_e.
  std::vector<EruptionEvent> events() const;
  std::size_t n_events() const { return m_events.size(); }
  const BubbleTracker& tracker() const { return m_tracker; }
  int n_frames() const { return m_n_frames; }

 private:
  struct FrameRecord {
    double time;
    std::vector<double> surface_heights;     // y_s per column [m]
    std::vector<double> surface_velocities;  // dy_s/dt per column [m/s]
    std::vector<double> upward_fluxes;       // f_i per column [kg/(m^2 s)]
    std::optional<SolidsColumns> solids;     // for the shell velocity; none without particle velocities
  };
  struct ClosedBubble {
    int track_id;
    std::vector<Index3> cells;
    Dome dome;
    double largest_tracer;  // max c over its cells [-]
  };
  struct RecentEruption {
    double window_end;        // t_e + reclosing_time x d_b/u_b [s]
    std::vector<long> cells;  // linear indices of the bubble's cells in its last closed frame, sorted
  };
  struct OpenEruption {
    EruptionEvent event;
    int apex_column;
    DomeShell shell;                               // of the last closed frame's dome
    double cap_time;                               // t_e + the cap of tau_2 [s]
    std::vector<std::pair<double, bool>> pockets;  // (frame time, pocket found) after t_e
  };

  // Opens the eruption of `bubble` at `time` unless it has fewer than minimum_bubble_cells cells.
  void consider_eruption(const ClosedBubble& bubble, EruptionCause cause, double time);
  // Marks as erupted the tracks born in this frame that re-close a recent eruption (see above): the
  // same dome that flickered shut and open again. `closed` and `track_ids` are the frame's bubbles.
  void mark_reclosings(const std::vector<const CellRegion*>& closed, const std::vector<int>& track_ids, double time);
  void open_eruption(const ClosedBubble& bubble, EruptionCause cause, double time);
  // The frame release over one interval between frames, clipped to the window.
  struct ReleaseInterval {
    std::size_t frame;  // the frame whose flux holds over the interval
    double from, to;    // [s]
    double rate;        // sum over columns of f_i x weight_i
  };
  // Per column: its xi-interval and its length inside [-X, X], the weight of its flux in the totals.
  struct ColumnSpans {
    std::vector<double> xi_low, xi_high, weight;
  };

  // The steps of add_frame: the grid and time checks, the frame record (returns the surface heights
  // y_s per column [m]), the pocket tests of open windows and the eruptions of this frame's bubbles.
  void check_frame(const StaggeredGrid& grid, double time);
  std::vector<double> record_frame(const StaggeredGrid& grid, const flow::FlowState& gas, const CellField& tracer,
                                   const std::vector<double>& particle_velocity);
  void test_pockets(const StaggeredGrid& grid, const CellField& tracer, double time);
  void find_eruptions(const StaggeredGrid& grid, const flow::FlowState& gas, const CellField& tracer,
                      const std::vector<double>& surface);
  void close_eruption(OpenEruption& eruption, bool is_complete);
  // The steps of close_eruption. release_intervals lists the frame intervals inside [start, cap_time];
  // release_profile fills `profile` up to `window_end` and returns the interval of the largest rate
  // (null when none); apex_velocity_at [m/s] records the peak's time and the velocity's source.
  ColumnSpans column_spans(const EruptionEvent& event) const;
  std::vector<ReleaseInterval> release_intervals(const ColumnSpans& columns, double start, double cap_time) const;
  const ReleaseInterval* release_profile(const std::vector<ReleaseInterval>& intervals, const ColumnSpans& columns,
                                         double eruption_time, double window_end, ReleaseProfile& profile) const;
  double apex_velocity_at(const FrameRecord& frame, OpenEruption& eruption) const;
  void drop_old_frames();

  EruptionSettings m_settings;
  double m_particle_diameter;
  BubbleTracker m_tracker;
  int m_n_frames = 0;
  StaggeredGrid m_grid;               // the first frame's; every frame must have its cells
  double m_first_frame_time = 0.0;    // of the first frame fed [s]
  double m_longest_pre_window = 0.0;  // tau_1 of the largest bubble the domain holds at the slowest rise [s]
  std::vector<double> m_previous_surface;
  std::deque<FrameRecord> m_history;
  std::vector<ClosedBubble> m_previous_bubbles;
  std::vector<OpenEruption> m_open;
  std::vector<RecentEruption> m_recent;  // eruptions whose re-closing window is open
  std::set<int> m_erupted_tracks;
  std::vector<EruptionEvent> m_events;
};

}  // namespace freeboard::diagnostics
