// Counter-rotating vortex pairs: the section of the toroidal vortex that an erupting bubble leaves in the
// freeboard (Levy & Lockwood 1983, AIChE J. 29, 889; Solimene et al. 2007, Chem. Eng. Sci. 62, 94), per
// frame and followed over the frames.
//
// A vortex ring rising with upflow on its axis cuts the x-y plane in two cores: the left one turns
// counter-clockwise (omega > 0), the right one clockwise (validation notes 3.3, step 8). Two cores of one
// frame are a pair when the counter-clockwise one lies left of the clockwise one (x_L < x_R), at about
// the same height, |y_L - y_R| <= `max_height_difference_ratio` (x_R - x_L), and about as strong,
// |Gamma_L + Gamma_R| / (|Gamma_L| + |Gamma_R|) <= `max_circulation_imbalance` (0.3, the notes). The
// notes' bound |y_L - y_R| < 0.25 d_b needs the erupting bubble's diameter; the separation stands in
// for it (about d_b at eruption, larger later). Candidates are taken best first (cost: the height ratio
// plus the imbalance), each core in one pair at most. The opposite arrangement (clockwise left) is the
// mean-flow recirculation of the freeboard, not a ring, and is no pair.
//
// Over the frames a pair is the same pair while the same two tracks (vortex_tracker.hpp) form it; its
// record keeps the times, separations s = x_R - x_L and midpoints, from which the lateral motion (the
// fitted ds/dt: each core moves ds/dt / 2 towards its wall) and the vertical motion (the fitted rise of
// the midpoint) follow, the two phases of the Levy-Lockwood picture. Deliberately not here: matching
// pairs to eruptions (which needs the eruption events of issue 7's other half).
#pragma once

#include <vector>

#include "diagnostics/vortex_cores.hpp"

namespace freeboard::diagnostics {

struct PairParameters {
  double max_height_difference_ratio = 0.25;   // |y_L - y_R| / (x_R - x_L) [-]
  double max_circulation_imbalance = 0.3;      // validation notes 3.3, step 8 [-]
};

// Indices into one frame's cores.
struct VortexPair {
  std::size_t left = 0;    // counter-clockwise
  std::size_t right = 0;   // clockwise
};

std::vector<VortexPair> find_vortex_pairs(const std::vector<VortexCore>& cores, const PairParameters& parameters);

struct VortexPairRecord {
  int id = 0;
  int left_track = 0, right_track = 0;
  std::vector<double> times;          // [s]
  std::vector<double> separations;    // x_R - x_L [m]
  std::vector<PlaneVector> midpoints; // [m]
};

// Pair records over the frames, one per pair of tracks.
class VortexPairHistory {
 public:
  // Adds the `pairs` of the frame at `time` [s], whose cores carry the track ids `track_ids`.
  void add_frame(double time, const std::vector<VortexCore>& cores, const std::vector<int>& track_ids,
                 const std::vector<VortexPair>& pairs);
  const std::vector<VortexPairRecord>& records() const { return m_records; }

 private:
  std::vector<VortexPairRecord> m_records;
};

// Fitted d(separation)/dt [m/s]: > 0 while the cores move apart, towards the walls.
double separation_rate(const VortexPairRecord& record);
// Fitted velocity of the midpoint [m/s]: (lateral, vertical).
PlaneVector midpoint_velocity(const VortexPairRecord& record);

}  // namespace freeboard::diagnostics
