// VortexFrame: the vortex diagnostics of one instant, the same for a run (on the fly) and for
// `freeboard analyse vortices` (from saved snapshots).
//
// The steps: 1. the masked gas plane (vortex_plane.hpp: eps > void_threshold); 2. Gamma1, Gamma2,
// lambda_ci and omega (vortex_criteria.hpp); 3. the cores (vortex_cores.hpp); 4. their tracks, the
// tracker advanced (vortex_tracker.hpp); 5. the counter-rotating pairs, added to the pair history
// (vortex_pairs.hpp). VortexParameters gathers every threshold with its default and reason. Knows no
// files (analyse/vortex_tables.hpp writes them).
#pragma once

#include <optional>
#include <vector>

#include "diagnostics/vortex_pairs.hpp"
#include "diagnostics/vortex_tracker.hpp"

namespace freeboard::diagnostics {

struct VortexParameters {
  // A cell is gas when eps > void_threshold: 0.95 masks cells with a solid fraction above 5 %, the
  // PIV-like rule of docs/model.md §22; about six of the paper's 1.2 mm beads in one
  // of its 3.28 x 3.6 x 9.6 mm cells (one bead is 0.8 %). 0.99 would mask a cell with two beads in it.
  double void_threshold = 0.95;
  // Only cells above the bed surface y_s(x) at this eps take part: the surface of the bubble
  // diagnostics (bubbles.hpp, their threshold 0.8), so that a vortex "in the freeboard" means the same
  // as an eruption's "above the surface". Unset: every height (analytic planes, the cavity).
  std::optional<double> surface_threshold = 0.8;
  CriteriaParameters criteria;
  CoreParameters cores;
  TrackingParameters tracking;
  PairParameters pairs;
};

struct VortexFrame {
  double time = 0.0;  // [s]
  std::vector<VortexCore> cores;
  std::vector<int> track_ids;  // one per core
  std::vector<VortexPair> pairs;
};

// Steps 2-5 on a plane that is already masked (step 1 done by the caller, or an analytic field).
VortexFrame measure_vortex_frame(double time, const VortexPlane& plane, const VortexParameters& parameters,
                                 VortexTracker& tracker, VortexPairHistory& pair_history);

// Steps 1-5 on the gas of a flow state.
VortexFrame measure_vortex_frame(double time, const StaggeredGrid& grid, const flow::FlowState& state,
                                 const VortexParameters& parameters, VortexTracker& tracker,
                                 VortexPairHistory& pair_history);

}  // namespace freeboard::diagnostics
