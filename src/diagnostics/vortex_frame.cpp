// VortexFrame: see vortex_frame.hpp.
#include "diagnostics/vortex_frame.hpp"

#include <algorithm>

namespace freeboard::diagnostics {

VortexFrame measure_vortex_frame(double time, const VortexPlane& plane, const VortexParameters& parameters,
                                 VortexTracker& tracker, VortexPairHistory& pair_history) {
  VortexFrame frame;
  frame.time = time;
  const VortexCriteria criteria = vortex_criteria(plane, parameters.criteria);
  frame.cores = find_vortex_cores(plane, criteria, parameters.criteria, parameters.cores);
  frame.track_ids = tracker.add_frame(time, frame.cores, std::max(plane.spacing[0], plane.spacing[1]));
  frame.pairs = find_vortex_pairs(frame.cores, parameters.pairs);
  pair_history.add_frame(time, frame.cores, frame.track_ids, frame.pairs);
  return frame;
}

VortexFrame measure_vortex_frame(double time, const StaggeredGrid& grid, const flow::FlowState& state,
                                 const VortexParameters& parameters, VortexTracker& tracker,
                                 VortexPairHistory& pair_history) {
  return measure_vortex_frame(time, gas_plane(grid, state, parameters.void_threshold, parameters.surface_threshold),
                              parameters, tracker, pair_history);
}

}  // namespace freeboard::diagnostics
