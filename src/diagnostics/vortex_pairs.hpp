// Counter-rotating vortex pairs: the section of the toroidal vortex that an erupting bubble leaves in the
// freeboard (Levy & Lockwood 1983, AIChE J. 29, 889; Solimene et al. 2007, Chem. Eng. Sci. 62, 94), per
// frame and followed over the frames.
//
// A vortex ring rising with upflow on its axis cuts the x-y plane in two cores: the left one turns
// counter-clockwise (omega > 0), the right one clockwise (docs/model.md §22). Two cores of one
// frame are a pair when the counter-clockwise one lies left of the clockwise one (x_L < x_R), at about
// the same height, |y_L - y_R| <= `max_height_difference_ratio` (x_R - x_L), and about as strong,
// |Gamma_L + Gamma_R| / (|Gamma_L| + |Gamma_R|) <= `max_circulation_imbalance` (0.3). The
// eruption rule's bound |y_L - y_R| < 0.25 d_b needs the erupting bubble's diameter; the separation stands in
// for it (about d_b at eruption, larger later). Candidates are taken best first (cost: the height ratio
// plus the imbalance), each core in one pair at most. The opposite arrangement (clockwise left) is the
// mean-flow recirculation of the freeboard, not a ring, and is no pair.
//
// Over the frames a pair is the same pair while the same two tracks (vortex_tracker.hpp) form it; its
// record keeps, per frame, the time and both cores' centres and circulations, from which the lateral
// motion (the fitted rate of the separation s = x_R - x_L: each core moves ds/dt / 2 towards its wall)
// and the vertical motion (the fitted rise of the midpoint) follow, the two phases of the Levy-Lockwood
// picture, over the whole record or a run of its frames. Deliberately not here: matching pairs to
// eruptions (eruption_vortex_match.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "diagnostics/vortex_cores.hpp"

namespace freeboard::diagnostics {

struct PairParameters {
  double max_height_difference_ratio = 0.25;  // |y_L - y_R| / (x_R - x_L) [-]
  double max_circulation_imbalance = 0.3;     // docs/model.md §22 [-]
};

// Indices into one frame's cores.
struct VortexPair {
  std::size_t left = 0;   // counter-clockwise
  std::size_t right = 0;  // clockwise
};

std::vector<VortexPair> find_vortex_pairs(const std::vector<VortexCore>& cores, const PairParameters& parameters);

struct VortexPairRecord {
  int id = 0;
  int left_track = 0, right_track = 0;
  std::vector<double> times;               // [s]
  std::vector<PlaneVector> left_centres;   // the counter-clockwise core [m]
  std::vector<PlaneVector> right_centres;  // the clockwise core [m]
  std::vector<double> left_circulations;   // [m^2/s], > 0
  std::vector<double> right_circulations;  // [m^2/s], < 0

  std::size_t n_frames() const { return times.size(); }
  // x_R - x_L of frame k [m].
  double separation(std::size_t k) const { return right_centres[k][0] - left_centres[k][0]; }
  // The midpoint of the two centres in frame k [m].
  PlaneVector midpoint(std::size_t k) const {
    return {0.5 * (left_centres[k][0] + right_centres[k][0]), 0.5 * (left_centres[k][1] + right_centres[k][1])};
  }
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

// Fitted d(separation)/dt over frames first..last (inclusive; all by default) [m/s]: > 0 while the
// cores move apart, towards the walls.
double separation_rate(const VortexPairRecord& record, std::size_t first = 0, std::size_t last = SIZE_MAX);
// Fitted velocity of the midpoint over frames first..last (inclusive; all by default) [m/s]: (lateral,
// vertical).
PlaneVector midpoint_velocity(const VortexPairRecord& record, std::size_t first = 0, std::size_t last = SIZE_MAX);

}  // namespace freeboard::diagnostics
