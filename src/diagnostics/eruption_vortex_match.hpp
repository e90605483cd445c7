// Eruption-vortex matching: whether an eruption (eruption_event.hpp) leaves the toroidal-vortex
// signature of Levy & Lockwood (1983, AIChE J. 29, 889) and Solimene et al. (2007, Chem. Eng. Sci. 62,
// 94) in the freeboard: a counter-rotating pair (vortex_pairs.hpp) that forms over the erupting dome,
// moves apart towards the walls, then rises. The rule is the toroidal signature of docs/model.md §22, with
// the erupting bubble's own d_b, apex x_0 and time t_e; the defaults of MatchParameters give each
// number its source.
//
// For an eruption with tau = d_b / max(u_b, u_min) (the bubble's own time, as in EruptionSettings'
// windows), a pair of tracks is its signature when, over the pair's frames k = 0, 1, ... from its first
// sighting t_0:
//   1. time:   t_e - n_b dt_frame <= t_0 <= t_e + k_w tau  (n_b = `frames_before_eruption`: the dome is
//              open to the gas a frame before the surface rule calls it erupted; k_w = `window_ratio`);
//   2. axis:   |(x_L + x_R)/2 - x_0| <= a d_b at k = 0 (a = `max_axis_offset_ratio`, 0.25);
//   3. level:  |y_L - y_R| <= b d_b (b = `max_height_difference_ratio`, 0.25); the frames
//              used are the leading run of frames that are level, at least 2 m - 1 of them (m =
//              `min_phase_frames`; the phases share their boundary frame);
//   4. phases: some split frame j cuts the used frames into phase 1, 0..j, and phase 2, j..n-1, each of
//              at least m frames, with fitted slopes (fitted_slope.hpp) of the separation s = x_R - x_L
//              and of the midpoint height y such that
//              phase 1 "towards the walls" (duration T_1):  ds/dt > 0, |dy/dt| < (ds/dt)/2, each
//                core moved (ds/dt)/2 T_1 >= n_c dx, and at frame j both cores within c W of their
//                walls (c = `wall_band_ratio`, 0.2; W the width between the walls);
//              phase 2 "upward" (T_2):  dy/dt > 0, dy/dt > |ds/dt|/2 and dy/dt T_2 >= n_c dy.
//              (ds/dt)/2 is each core's speed towards its wall, so each phase is the motion that
//              dominates; the phase-1 inequality and dy/dt > 0 are the rule's, the phase-2 dominance is
//              its mirror [our reading]. n_c = `min_phase_displacement_cells` (dx, dy the cell edges)
//              keeps noise on a still pair from passing for motion. Of several valid splits the one
//              with the least squared residual of s and y about the two fitted lines (the best
//              two-segment fit) is taken.
// Each pair is the signature of one eruption at most: the matching (eruption, pair) combinations are
// taken in order of |t_0 - t_e|. An eruption without one reports, of the pairs in its window that are
// no other eruption's signature, the one that came furthest through the steps (status), the earliest of
// equals; "no-pair-in-window" when there is none. Deliberately not here: finding pairs (vortex_pairs.hpp),
// eruptions (eruption_analysis.hpp) and files (analyse/vortex_tables.hpp).
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "diagnostics/eruption_event.hpp"
#include "diagnostics/release_frequencies.hpp"
#include "diagnostics/vortex_pairs.hpp"

namespace freeboard::diagnostics {

struct MatchParameters {
  // The window opens this many frame intervals before t_e (with half a frame of slack against
  // round-off in saved times): the gas leaves through a dome a frame before it counts as erupted.
  double frames_before_eruption = 1.0;
  // ... and closes window_ratio tau after t_e: a ring rolls up while the bubble's gas leaves, which takes
  // about the time the bubble needs to rise its own diameter; later pairs are not its gas.
  double window_ratio = 1.0;
  double minimum_rise_velocity = 0.05;        // u_min, the floor on u_b in tau [m/s] (EruptionSettings')
  double max_axis_offset_ratio = 0.25;        // a: midpoint from the apex [d_b] (docs/model.md §22)
  double max_height_difference_ratio = 0.25;  // b: |y_L - y_R| [d_b] (docs/model.md §22)
  double wall_band_ratio = 0.2;               // c: the cores' distance to their walls ending phase 1 [W] (notes)
  int min_phase_frames = 2;                   // m: frames per phase; a slope needs two
  // n_c: the centres are good to about a tenth of a cell (docs/vortex-detection.md, 3), so a cell of
  // motion in a phase is resolved, and the noise of a still pair is not taken for one.
  double min_phase_displacement_cells = 1.0;
};

// The frames the pairs were found in.
struct VortexSeriesExtent {
  double frame_interval = 0.0;    // dt_frame [s]
  double first_frame_time = 0.0;  // [s]; after 0 in a segment of a carried run
  double last_frame_time = 0.0;   // [s]
  double left_wall = 0.0;         // x of the walls [m]
  double right_wall = 0.0;
  PlaneVector cell_size = {0.0, 0.0};  // dx, dy [m]
};

// How far an eruption's best pair came through the steps of the rule, in that order.
enum class SignatureStatus {
  no_pair_in_window,
  off_axis,
  not_level,
  too_short,
  no_wall_phase,
  no_upward_phase,
  toroidal_pair
};
inline constexpr std::array<std::string_view, 7> signature_status_names = {"no-pair-in-window", "off-axis",
                                                                           "not-level",         "too-short",
                                                                           "no-wall-phase",     "no-upward-phase",
                                                                           "toroidal-pair"};
constexpr std::string_view name(SignatureStatus status) { return signature_status_names[static_cast<int>(status)]; }

// One eruption's answer. NaN stands for what the status leaves unknown.
struct EruptionVortexMatch {
  std::size_t eruption = 0;  // index into the events
  SignatureStatus status = SignatureStatus::no_pair_in_window;
  int pair = -1;                                // the pair record's id, -1 without one
  double window_start = 0.0, window_end = 0.0;  // [s]
  bool is_window_complete = true;      // false when the frames began after window_start or ended before window_end
  double delay = 0.0;                  // t_0 - t_e [s]
  double axis_offset = 0.0;            // (x_L + x_R)/2 - x_0 at t_0 [m]
  double height_difference = 0.0;      // max |y_L - y_R| over the frames used [m]
  int n_frames = 0;                    // frames used
  double wall_phase_duration = 0.0;    // phase 1 [s]
  double separation_rate = 0.0;        // ds/dt in phase 1 [m/s]
  double upward_phase_duration = 0.0;  // phase 2 [s]
  double rise_velocity = 0.0;          // dy/dt of the midpoint in phase 2 [m/s]
  double left_circulation = 0.0;       // mean over the frames used [m^2/s], > 0
  double right_circulation = 0.0;      // [m^2/s], < 0
  bool has_signature() const { return status == SignatureStatus::toroidal_pair; }
};

// One match per event, in event order.
std::vector<EruptionVortexMatch> match_eruptions_to_vortex_pairs(const std::vector<EruptionEvent>& events,
                                                                 const std::vector<VortexPairRecord>& pairs,
                                                                 const VortexSeriesExtent& extent,
                                                                 const MatchParameters& parameters = {});

// The fraction of eruptions with a signature and its Wilson 95 % interval (release_frequencies.hpp);
// NaN without eruptions.
struct SignatureFrequency {
  int n_eruptions = 0;
  int n_with_signature = 0;
  double fraction = 0.0;
  ProportionInterval interval;
};
SignatureFrequency signature_frequency(const std::vector<EruptionVortexMatch>& matches);
SignatureFrequency signature_frequency(int n_with_signature, int n_eruptions);  // of counts (pooled tables)

}  // namespace freeboard::diagnostics
