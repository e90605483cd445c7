// Vortex tracking: a core keeps its track through gaps of up to two frames and loses it after three;
// a core of the other sense never continues a track; a counter-rotating Lamb-Oseen pair rising and
// spreading is one pair of two tracks with the right senses, its motion measured; the mirrored
// arrangement (the mean-flow cells) is no pair.
#include <catch2/catch.hpp>

#include <cmath>

#include "diagnostics/vortex_frame.hpp"
#include "support/approx.hpp"
#include "support/vortex_builders.hpp"

using namespace freeboard;
using namespace freeboard::diagnostics;
using freeboard::testing::approx;
using freeboard::testing::LambOseen;

namespace {

constexpr double cell = 1e-3;  // [m]

// A core of `sense` at `centre`, moving at `velocity`, 2 mm in radius.
VortexCore core_at(int sense, PlaneVector centre, PlaneVector velocity) {
  VortexCore core;
  core.sense = sense;
  core.centre = centre;
  core.velocity = velocity;
  core.equivalent_radius = 2e-3;
  core.circulation = sense * 0.01;
  return core;
}

}  // namespace

TEST_CASE("vortex tracks bridge gaps of two frames and end after three", "[unit][diagnostics]") {
  VortexTracker tracker;
  const double dt = 0.01, speed = 0.5;  // 5 mm per frame, 2.5 core radii: only the prediction finds it
  // Frames 0..9. Vortex A (counter-clockwise) is hidden in frames 3 and 4; vortex B (clockwise) in
  // frames 3, 4 and 5. Both move up at 0.5 m/s, 30 mm apart.
  std::vector<std::vector<int>> ids;
  for (int frame = 0; frame < 10; ++frame) {
    const double time = frame * dt, height = 0.01 + speed * time;
    std::vector<VortexCore> cores;
    if (frame != 3 && frame != 4) cores.push_back(core_at(1, {0.02, height}, {0.0, speed}));
    if (frame < 3 || frame > 5) cores.push_back(core_at(-1, {0.05, height}, {0.0, speed}));
    ids.push_back(tracker.add_frame(time, cores, cell));
  }
  const std::vector<VortexTrack>& tracks = tracker.tracks();
  REQUIRE(tracks.size() == 3);
  // A: one track through the two-frame gap, seen in 8 frames, still open.
  CHECK(tracks[0].sense == 1);
  CHECK(tracks[0].times.size() == 8);
  CHECK(tracks[0].is_open);
  CHECK(ids[5][0] == 0);
  CHECK(ids[9][0] == 0);
  // B: ended after the third missed frame (its death the last time seen, frame 2); back in frame 6 as
  // a new track 2.
  CHECK(tracks[1].sense == -1);
  CHECK_FALSE(tracks[1].is_open);
  CHECK(tracks[1].times.back() == approx(2 * dt, 1e-15, 0.0));  // the frame time, to round-off
  CHECK(ids[6][1] == 2);
  CHECK(tracks[2].times.size() == 4);
  CHECK(tracks[2].sense == -1);
}

TEST_CASE("a vortex of the other sense never continues a track", "[unit][diagnostics]") {
  VortexTracker tracker;
  tracker.add_frame(0.0, {core_at(1, {0.02, 0.02}, {0.0, 0.0})}, cell);
  // Exactly where the counter-clockwise one was, but clockwise: a birth, and the first track misses.
  const std::vector<int> ids = tracker.add_frame(0.01, {core_at(-1, {0.02, 0.02}, {0.0, 0.0})}, cell);
  CHECK(ids == std::vector<int>{1});
  CHECK(tracker.tracks()[0].times.size() == 1);
  CHECK(tracker.tracks()[0].missed_frames == 1);
}

TEST_CASE("a rising, spreading counter-rotating Lamb-Oseen pair is one pair of two tracks", "[unit][diagnostics]") {
  // 80 x 64 cells of 1 mm. Cores of r_c = 4 mm, Gamma = +-0.01 m^2/s; counter-clockwise on the left;
  // the pair 24 mm apart at first, spreading at 0.2 m/s and rising at 0.5 m/s through a 0.3 m/s upflow.
  const double dt = 0.004, spreading = 0.2, rise = 0.5;
  const int n_frames = 6;
  VortexParameters parameters;
  VortexTracker tracker(parameters.tracking);
  VortexPairHistory history;
  for (int frame = 0; frame < n_frames; ++frame) {
    const double time = frame * dt;
    const double separation = 0.024 + spreading * time, height = 0.02 + rise * time;
    const LambOseen left{{0.0403 - 0.5 * separation, height}, 0.01, 0.004};
    const LambOseen right{{0.0403 + 0.5 * separation, height}, -0.01, 0.004};
    const VortexFrame measured =
        measure_vortex_frame(time, testing::lamb_oseen_plane(80, 64, cell, {left, right}, {0.0, 0.3}), parameters,
                             tracker, history);
    INFO("frame " << frame);
    REQUIRE(measured.cores.size() == 2);
    REQUIRE(measured.pairs.size() == 1);
    const VortexCore& measured_left = measured.cores[measured.pairs[0].left];
    CHECK(measured_left.sense == 1);
    CHECK(measured.cores[measured.pairs[0].right].sense == -1);
    // Each centre within a cell of its Lamb-Oseen centre (the other vortex strains the field, so the
    // fit is not as exact as for one vortex alone).
    CHECK(std::hypot(measured_left.centre[0] - left.centre[0], measured_left.centre[1] - left.centre[1]) < cell);
    CHECK(measured.track_ids[measured.pairs[0].left] == 0);
    CHECK(measured.track_ids[measured.pairs[0].right] == 1);
  }
  REQUIRE(tracker.tracks().size() == 2);
  CHECK(tracker.tracks()[0].sense == 1);
  CHECK(tracker.tracks()[1].sense == -1);
  CHECK(tracker.tracks()[0].times.size() == std::size_t(n_frames));
  REQUIRE(history.records().size() == 1);
  const VortexPairRecord& pair = history.records()[0];
  CHECK(pair.left_track == 0);
  CHECK(pair.right_track == 1);
  CHECK(pair.times.size() == std::size_t(n_frames));
  const PlaneVector midpoint = midpoint_velocity(pair);
  WARN("pair: separation rate " << separation_rate(pair) << " m/s (set 0.2), midpoint velocity (" << midpoint[0] << ", "
                                << midpoint[1] << ") m/s (set 0, 0.5)");
  // Over 20 ms the pair spreads 4 mm and rises 10 mm; centres good to a small fraction of a cell give
  // the fitted rates within 5 % (measured below 1 %) and a lateral drift below 5 % of the rise.
  CHECK(separation_rate(pair) == approx(spreading, 0.0, 0.05));
  CHECK(midpoint[1] == approx(rise, 0.0, 0.05));
  CHECK(midpoint[0] == approx(0.0, 0.05 * rise, 0.0));
}

TEST_CASE("the mirrored arrangement, clockwise on the left, is no vortex pair", "[unit][diagnostics]") {
  // The time-averaged freeboard cells turn this way (down at the centre): recirculation, not a ring.
  const LambOseen left{{0.028, 0.03}, -0.01, 0.004}, right{{0.052, 0.03}, 0.01, 0.004};
  VortexParameters parameters;
  VortexTracker tracker;
  VortexPairHistory history;
  const VortexFrame frame =
      measure_vortex_frame(0.0, testing::lamb_oseen_plane(80, 64, cell, {left, right}), parameters, tracker, history);
  CHECK(frame.cores.size() == 2);
  CHECK(frame.pairs.empty());
  // Unequal strengths are no pair either: Gamma 0.01 against 0.004 is an imbalance of 0.43 > 0.3.
  const LambOseen strong{{0.028, 0.03}, 0.01, 0.004}, weak{{0.052, 0.03}, -0.004, 0.004};
  const VortexFrame unequal =
      measure_vortex_frame(0.0, testing::lamb_oseen_plane(80, 64, cell, {strong, weak}), parameters, tracker, history);
  CHECK(unequal.cores.size() == 2);
  CHECK(unequal.pairs.empty());
}
