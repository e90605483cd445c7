// vortex_tables: the vortex diagnostics of a series of frames as tables, written the same way to
// CSV and to vortices.h5 (io/column_table.hpp), by `freeboard analyse vortices` and, later, by a run.
//
//   cores:  one row per core per frame: time [s], track id, sense (+1 counter-clockwise), cells, area
//           [m^2], equivalent radius [m], centre x, y [m], convection velocity x, y [m/s], circulation
//           [m^2/s], peak |Gamma1|, fraction of cells with lambda_ci > 0, peak lambda_ci [1/s]
//           (diagnostics/vortex_cores.hpp); a track's rows are its path;
//   tracks: one row per track: id, sense, frames seen, birth and death time (the first and last time
//           seen) [s], is_open (1: not ended by the last frame, so its death is only the last sighting),
//           mean circulation [m^2/s], path start and end x, y [m] (diagnostics/vortex_tracker.hpp);
//   pairs:  one row per counter-rotating pair of tracks: id, left (counter-clockwise) and right tracks,
//           frames, first and last time [s], separation x_R - x_L first and last [m], midpoint first and
//           last x, y [m], fitted separation rate [m/s] and midpoint velocity x, y [m/s]
//           (diagnostics/vortex_pairs.hpp);
//   eruption_vortices: one row per eruption of a given eruption table: eruption number, bubble track,
//           t_e [s], x_0, d_b [m], the window [s] and whether the frames covered it, whether a toroidal
//           pair followed (1/0), the pair id (-1: none), its delay t_0 - t_e [s], axis offset and
//           largest height difference [m], frames used, the towards-walls phase (duration [s],
//           separation rate [m/s]), the upward phase (duration [s], rise velocity [m/s]), the mean
//           circulations of the left and right cores [m^2/s] and the status
//           (diagnostics/eruption_vortex_match.hpp; NaN where the status leaves a value unknown).
#pragma once

#include <vector>

#include "diagnostics/eruption_vortex_match.hpp"
#include "diagnostics/vortex_frame.hpp"
#include "io/column_table.hpp"

namespace freeboard::analyse {

io::ColumnTable vortex_core_table(const std::vector<diagnostics::VortexFrame>& frames);
io::ColumnTable vortex_track_table(const std::vector<diagnostics::VortexTrack>& tracks);
io::ColumnTable vortex_pair_table(const std::vector<diagnostics::VortexPairRecord>& records);
io::ColumnTable eruption_vortex_table(const std::vector<diagnostics::EruptionVortexMatch>& matches,
                                      const std::vector<diagnostics::EruptionEvent>& events);

}  // namespace freeboard::analyse
