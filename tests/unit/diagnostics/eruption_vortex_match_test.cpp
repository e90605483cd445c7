// Eruption-vortex matching: a counter-rotating Lamb-Oseen pair that forms over the apex after t_e,
// moves apart to the walls and then rises is the eruption's toroidal signature, with the delay and both
// phases measured; the same pair off the apex, before the window, not level within 0.25 d_b, only
// separating, only rising, stopping short of the walls or rising by less than a cell is not, and
// neither is a co-rotating pair;
// a pair is the signature of one eruption at most; the fraction of eruptions with one and its Wilson
// interval; a window the frames began or ended inside is incomplete.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "diagnostics/eruption_vortex_match.hpp"
#include "diagnostics/vortex_frame.hpp"
#include "support/approx.hpp"
#include "support/vortex_builders.hpp"

using namespace freeboard;
using namespace freeboard::diagnostics;
using freeboard::testing::approx;
using freeboard::testing::LambOseen;

namespace {

// 80 x 64 cells of 1 mm, walls at x = 0 and 80 mm: the wall band 0.2 W is 16 mm. Frames 5 ms apart from
// t = 20 ms, 11 of them: frames 0-5 the first phase, 5-10 the second. The series itself begins at 0:
// its frames before 20 ms hold no pair, so windows from 0 on are covered.
constexpr double cell = 1e-3, frame_interval = 0.005, first_time = 0.02, axis = 0.0403;
constexpr int n_frames = 11, split_frame = 5;
const VortexSeriesExtent extent{frame_interval, 0.0,         first_time + (n_frames - 1) * frame_interval, 0.0,
                                0.08,           {cell, cell}};

// Where the pair is in one frame: separation x_R - x_L and the heights of the two cores [m].
struct PairPlace {
  double separation, left_height, right_height;
};

// The pair records the detector finds in frames of a Lamb-Oseen pair (r_c = 4 mm, |Gamma| = 0.01 m^2/s,
// counter-clockwise on the left unless `right_circulation` says otherwise) about x = `axis`, in a
// 0.3 m/s upflow, placed by `place(frame)`.
std::vector<VortexPairRecord> detected_pairs(const std::function<PairPlace(int)>& place,
                                             double right_circulation = -0.01) {
  VortexParameters parameters;
  VortexTracker tracker(parameters.tracking);
  VortexPairHistory history;
  for (int frame = 0; frame < n_frames; ++frame) {
    const PairPlace where = place(frame);
    const LambOseen left{{axis - 0.5 * where.separation, where.left_height}, 0.01, 0.004};
    const LambOseen right{{axis + 0.5 * where.separation, where.right_height}, right_circulation, 0.004};
    const VortexFrame measured =
        measure_vortex_frame(first_time + frame * frame_interval,
                             testing::lamb_oseen_plane(80, 64, cell, {left, right}, {0.0, 0.3}), parameters, tracker,
                             history);
    INFO("frame " << frame);
    REQUIRE(measured.cores.size() == 2);
  }
  return history.records();
}

// The Levy-Lockwood motion: 30 mm apart, spreading at 0.8 m/s (each core 0.4 m/s towards its wall) to
// 50 mm, 15 mm from each wall at frame 5; then rising at 0.5 m/s at constant separation. `tilt` [m]
// raises the left core above the right one.
PairPlace toroidal(int frame, double tilt = 0.0) {
  const double spreading_time = std::min(frame, split_frame) * frame_interval;
  const double rising_time = std::max(frame - split_frame, 0) * frame_interval;
  const double height = 0.02 + 0.5 * rising_time;
  return {0.03 + 0.8 * spreading_time, height + tilt, height};
}

// An eruption at t_e [s] with its apex at x_0 [m]: d_b = 30 mm, u_b = 0.6 m/s, so tau = 50 ms and the
// window [t_e - 5 ms, t_e + 50 ms]; both bounds 0.25 d_b are 7.5 mm.
EruptionEvent eruption(double eruption_time, double apex_x = axis, double bubble_diameter = 0.03) {
  EruptionEvent event;
  event.eruption_time = eruption_time;
  event.apex_x = apex_x;
  event.apex_height = 0.015;
  event.half_width = 0.5 * bubble_diameter;
  event.bubble_diameter = bubble_diameter;
  event.rise_velocity = 0.6;
  return event;
}

EruptionVortexMatch match_one(const EruptionEvent& event, const std::vector<VortexPairRecord>& pairs) {
  const std::vector<EruptionVortexMatch> matches = match_eruptions_to_vortex_pairs({event}, pairs, extent);
  REQUIRE(matches.size() == 1);
  return matches[0];
}

}  // namespace

TEST_CASE("a pair that spreads to the walls and then rises after t_e over the apex is the eruption's signature",
          "[unit][diagnostics]") {
  const std::vector<VortexPairRecord> pairs = detected_pairs([](int frame) { return toroidal(frame); });
  REQUIRE(pairs.size() == 1);
  REQUIRE(pairs[0].n_frames() == std::size_t(n_frames));
  const EruptionVortexMatch match = match_one(eruption(0.01), pairs);
  WARN("separation rate " << match.separation_rate << " m/s (set 0.8), rise " << match.rise_velocity
                          << " m/s (set 0.5), circulations " << match.left_circulation << ", "
                          << match.right_circulation << " m^2/s, axis offset " << match.axis_offset << " m");
  CHECK(match.status == SignatureStatus::toroidal_pair);
  CHECK(match.has_signature());
  CHECK(match.pair == 0);
  CHECK(match.n_frames == n_frames);
  // Frame times and t_e are sums of a few decimals: equal to round-off.
  CHECK(match.delay == approx(0.01, 1e-12, 0.0));
  CHECK(match.window_start == approx(0.005, 1e-12, 0.0));
  CHECK(match.window_end == approx(0.06, 1e-12, 0.0));
  CHECK(match.is_window_complete);
  // The same frames as a segment that began at 20 ms (a carried run) did not cover the window from 5 ms:
  // the pair is still found, but the eruption is not to be pooled. A 15 mm bubble at 25 ms has the
  // window [20, 50] ms, which the segment covers.
  VortexSeriesExtent segment = extent;
  segment.first_frame_time = first_time;
  const EruptionVortexMatch cut = match_eruptions_to_vortex_pairs({eruption(0.01)}, pairs, segment)[0];
  CHECK(cut.has_signature());
  CHECK_FALSE(cut.is_window_complete);
  const EruptionEvent covered = eruption(first_time + frame_interval, axis, 0.015);
  CHECK(match_eruptions_to_vortex_pairs({covered}, pairs, segment)[0].is_window_complete);
  // The best two-segment fit splits at the kink, frame 5: both durations are exact frame spacings.
  CHECK(match.wall_phase_duration == approx(split_frame * frame_interval, 1e-12, 0.0));
  CHECK(match.upward_phase_duration == approx((n_frames - 1 - split_frame) * frame_interval, 1e-12, 0.0));
  // Centres good to a small fraction of a cell over 20 mm of spreading and 12.5 mm of rise give the
  // rates within 5 % (the pair test of vortex_tracking_test.cpp measures below 1 %).
  CHECK(match.separation_rate == approx(0.8, 0.0, 0.05));
  CHECK(match.rise_velocity == approx(0.5, 0.0, 0.05));
  // The midpoint is on the apex to within a cell, the pair level to within a cell.
  CHECK(std::fabs(match.axis_offset) < cell);
  CHECK(match.height_difference < cell);
  // The detected cores hold about 3/4 of each vortex's 0.01 m^2/s (docs/vortex-detection.md, 3): the
  // signs are the ring's, the strengths equal within 2 % (measured 0.3 %: the pair is mirror-symmetric up to the
  // off-grid axis).
  CHECK(match.left_circulation > 0.5 * 0.01);
  CHECK(match.right_circulation < -0.5 * 0.01);
  CHECK(match.left_circulation == approx(-match.right_circulation, 0.0, 0.02));
}

TEST_CASE("the pair is no signature off the apex, outside the window or not level within 0.25 d_b",
          "[unit][diagnostics]") {
  const std::vector<VortexPairRecord> pairs = detected_pairs([](int frame) { return toroidal(frame); });
  REQUIRE(pairs.size() == 1);
  // Off the apex: 10 mm > 0.25 d_b = 7.5 mm; 5 mm is within it.
  const EruptionVortexMatch off = match_one(eruption(0.01, axis + 0.01), pairs);
  CHECK(off.status == SignatureStatus::off_axis);
  CHECK(off.pair == 0);
  CHECK(off.axis_offset == approx(-0.01, cell, 0.0));  // the pair's midpoint to within a cell
  CHECK(std::isnan(off.separation_rate));
  CHECK(match_one(eruption(0.01, axis + 0.005), pairs).has_signature());
  // First seen two frames before t_e: before the window, which opens one frame before t_e. One frame
  // before it is inside, with a negative delay.
  const EruptionVortexMatch early = match_one(eruption(first_time + 2 * frame_interval), pairs);
  CHECK(early.status == SignatureStatus::no_pair_in_window);
  CHECK(early.pair == -1);
  CHECK(std::isnan(early.delay));
  const EruptionVortexMatch just = match_one(eruption(first_time + frame_interval), pairs);
  CHECK(just.has_signature());
  CHECK(just.delay == approx(-frame_interval, 1e-12, 0.0));  // round-off of the frame times
  // After the window: t_e + tau = 10 ms ends it before the first sighting at 20 ms.
  CHECK(match_one(eruption(-0.04), pairs).status == SignatureStatus::no_pair_in_window);

  // The left core 6 mm above the right: level within 0.25 d_b = 7.5 mm for d_b = 30 mm, not for
  // d_b = 20 mm (5 mm), although the pair detector's own bound, 0.25 of the 30-50 mm separation, keeps it.
  const std::vector<VortexPairRecord> tilted = detected_pairs([](int frame) { return toroidal(frame, 0.006); });
  REQUIRE(tilted.size() == 1);
  CHECK(match_one(eruption(0.01), tilted).has_signature());
  const EruptionVortexMatch small_bubble = match_one(eruption(0.01, axis, 0.02), tilted);
  CHECK(small_bubble.status == SignatureStatus::not_level);
  CHECK(small_bubble.height_difference == approx(0.006, cell, 0.0));  // the tilt to within a cell
}

TEST_CASE(
    "both phases are needed: spreading alone, rising alone, spreading short of the walls or an unresolved rise is no "
    "signature",
    "[unit][diagnostics]") {
  // Spreads to the walls as before, then stays where it is.
  const std::vector<VortexPairRecord> spreading =
      detected_pairs([](int frame) { return toroidal(std::min(frame, split_frame)); });
  REQUIRE(spreading.size() == 1);
  CHECK(match_one(eruption(0.01), spreading).status == SignatureStatus::no_upward_phase);
  // Already 50 mm apart, only rising.
  const std::vector<VortexPairRecord> rising = detected_pairs([](int frame) {
    const double height = 0.02 + 0.5 * frame * frame_interval;
    return PairPlace{0.05, height, height};
  });
  REQUIRE(rising.size() == 1);
  CHECK(match_one(eruption(0.01), rising).status == SignatureStatus::no_wall_phase);
  // Spreading at 0.4 m/s to 40 mm only (20 mm from each wall, outside the 16 mm band), then rising.
  const std::vector<VortexPairRecord> short_of_walls = detected_pairs([](int frame) {
    PairPlace place = toroidal(frame);
    place.separation = 0.03 + 0.4 * std::min(frame, split_frame) * frame_interval;
    return place;
  });
  REQUIRE(short_of_walls.size() == 1);
  CHECK(match_one(eruption(0.01), short_of_walls).status == SignatureStatus::no_wall_phase);
  // Rising at 0.02 m/s after the spreading: 0.5 mm, half a cell, in the 25 ms of the second phase, which
  // a centre good to a tenth of a cell does not resolve as motion; at 0.08 m/s (2 mm) it does.
  auto slow_rise = [](double rise) {
    return detected_pairs([rise](int frame) {
      PairPlace place = toroidal(frame);
      place.left_height = place.right_height = 0.02 + rise * std::max(frame - split_frame, 0) * frame_interval;
      return place;
    });
  };
  CHECK(match_one(eruption(0.01), slow_rise(0.02)).status == SignatureStatus::no_upward_phase);
  CHECK(match_one(eruption(0.01), slow_rise(0.08)).has_signature());
  // Each phase's motion must dominate. Rising at 0.5 m/s while spreading at 0.5 m/s (each core 0.25 m/s
  // sideways) from the start: it reaches the wall band at frame 8, but never moved mainly sideways.
  const std::vector<VortexPairRecord> diagonal = detected_pairs([](int frame) {
    const double time = frame * frame_interval, height = 0.02 + 0.5 * time;
    return PairPlace{0.03 + 0.5 * time, height, height};
  });
  REQUIRE(diagonal.size() == 1);
  CHECK(match_one(eruption(0.01), diagonal).status == SignatureStatus::no_wall_phase);
  // Spreading to the walls, then rising at 0.1 m/s (2.5 mm, resolved) while still spreading at 0.4 m/s
  // (each core 0.2 m/s sideways, to 10 mm from its wall): the second phase is not mainly upward.
  const std::vector<VortexPairRecord> still_spreading = detected_pairs([](int frame) {
    PairPlace place = toroidal(frame);
    const double late = std::max(frame - split_frame, 0) * frame_interval;
    place.separation += 0.4 * late;
    place.left_height = place.right_height = 0.02 + 0.1 * late;
    return place;
  });
  REQUIRE(still_spreading.size() == 1);
  CHECK(match_one(eruption(0.01), still_spreading).status == SignatureStatus::no_upward_phase);
}

TEST_CASE("a co-rotating pair is no signature", "[unit][diagnostics]") {
  // Both counter-clockwise, moving like the ring: two cores, no counter-rotating pair, nothing to match.
  const std::vector<VortexPairRecord> pairs = detected_pairs([](int frame) { return toroidal(frame); }, 0.01);
  CHECK(pairs.empty());
  const EruptionVortexMatch match = match_one(eruption(0.01), pairs);
  CHECK(match.status == SignatureStatus::no_pair_in_window);
  CHECK_FALSE(match.has_signature());
}

TEST_CASE("a pair is the signature of one eruption at most, and the fraction has a Wilson interval",
          "[unit][diagnostics]") {
  const std::vector<VortexPairRecord> pairs = detected_pairs([](int frame) { return toroidal(frame); });
  // Both windows hold the pair; the eruption 5 ms before it gets it, the one 10 ms before does not.
  const std::vector<EruptionVortexMatch> matches =
      match_eruptions_to_vortex_pairs({eruption(0.01), eruption(0.015)}, pairs, extent);
  REQUIRE(matches.size() == 2);
  CHECK(matches[0].eruption == 0);
  CHECK(matches[0].status == SignatureStatus::no_pair_in_window);
  CHECK(matches[1].has_signature());
  CHECK(matches[1].delay == approx(0.005, 1e-12, 0.0));  // round-off of the frame times
  const SignatureFrequency frequency = signature_frequency(matches);
  CHECK(frequency.n_eruptions == 2);
  CHECK(frequency.n_with_signature == 1);
  CHECK(frequency.fraction == 0.5);
  // Wilson at z = 1.959964, k = 1, n = 2: centre 1/2, half-width z/(1 + z^2/2) sqrt(1/8 + z^2/16);
  // evaluated independently to 16 digits, compared to round-off.
  CHECK(frequency.interval.lower == approx(0.09453120463920084, 1e-14, 0.0));
  CHECK(frequency.interval.upper == approx(0.9054687953607992, 1e-14, 0.0));
  // 0 of 1: [0, 0.7934506882081973], the interval of the release classes' 0-of-1 rows.
  const SignatureFrequency none = signature_frequency({matches[0]});
  CHECK(none.fraction == 0.0);
  CHECK(none.interval.lower == 0.0);
  CHECK(none.interval.upper == approx(0.7934506882081973, 1e-14, 0.0));
  CHECK(std::isnan(signature_frequency({}).fraction));
}
