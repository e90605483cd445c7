// VortexTracker: vortex cores followed from frame to frame into tracks, with births, deaths and paths.
//
// The rules of the tracking rules of docs/model.md §22: a core
// continues an open track only when it turns the same way (same sense) and lies within the search
// radius of the track's predicted position,
//   x_pred = x_last + u_c,last (t - t_last),   R_s = max(r_e,last, |u_c,last| (t - t_last)) + m dx,
// with m = `search_margin_cells` and dx the larger cell edge. Candidates are taken cheapest first, each
// core and track once, with the cost |x - x_pred| / R_s + w |ln(Gamma / Gamma_last)| (w =
// `strength_weight`): a strength jump is penalised, not forbidden. With a handful of cores per frame the
// greedy order gives the assignment the Hungarian algorithm would; it is a deliberate
// simplification. A track that no core continues misses the frame; one that has missed more than
// `max_missed_frames` in a row ends (its death is the last time it was seen), so a vortex hidden for two
// frames (by a splash that masks its cells, or a dip of |Gamma1| below the threshold) keeps its id. A
// core that continues no track starts one (a birth). Deliberately not here: merges and splits (a merged
// vortex continues one track and ends the other), files.
#pragma once

#include <vector>

#include "diagnostics/vortex_cores.hpp"

namespace freeboard::diagnostics {

struct TrackingParameters {
  int max_missed_frames = 2;         // frames in a row a track may miss and go on (docs/model.md §22)
  double search_margin_cells = 2.0;  // m in R_s [cells]
  double strength_weight = 0.5;      // w in the cost [-]
};

struct VortexTrack {
  int id = 0;
  int sense = 0;                   // +1 counter-clockwise, -1 clockwise
  std::vector<double> times;       // [s], the frames the core was seen
  std::vector<VortexCore> states;  // the core at each of them
  int missed_frames = 0;           // frames missed since it was last seen
  bool is_open = true;             // may still be continued
};

class VortexTracker {
 public:
  explicit VortexTracker(TrackingParameters parameters = {});

  // Matches `cores` at `time` [s] to the open tracks; `cell_size` is the larger cell edge [m]. Returns the
  // track id of each core, in order.
  std::vector<int> add_frame(double time, const std::vector<VortexCore>& cores, double cell_size);
  const std::vector<VortexTrack>& tracks() const { return m_tracks; }

 private:
  TrackingParameters m_parameters;
  std::vector<VortexTrack> m_tracks;
};

// The mean circulation of a track's states [m^2/s].
double mean_circulation(const VortexTrack& track);

}  // namespace freeboard::diagnostics
