// Eruption-vortex matching: see eruption_vortex_match.hpp.
#include "diagnostics/eruption_vortex_match.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace freeboard::diagnostics {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The sum of squared residuals of value(k) about the line of slope `slope` through the mean of frames
// first..last (the least-squares line when `slope` is the fitted one) [m^2].
template <class Value>
double squared_residual(const VortexPairRecord& pair, std::size_t first, std::size_t last, double slope,
                        Value&& value) {
  double mean_time = 0.0, mean_value = 0.0;
  const double n = double(last - first + 1);
  for (std::size_t k = first; k <= last; ++k) {
    mean_time += pair.times[k] / n;
    mean_value += value(k) / n;
  }
  double residual = 0.0;
  for (std::size_t k = first; k <= last; ++k) {
    const double miss = value(k) - mean_value - slope * (pair.times[k] - mean_time);
    residual += miss * miss;
  }
  return residual;
}

// The fitted slopes of the separation and of the midpoint height over frames first..last
// (vortex_pairs.hpp), and their summed squared residuals [m^2].
struct PhaseFit {
  double separation_rate = 0.0, rise_velocity = 0.0, residual = 0.0;
};

PhaseFit fit_phase(const VortexPairRecord& pair, std::size_t first, std::size_t last) {
  PhaseFit fit;
  fit.separation_rate = separation_rate(pair, first, last);
  fit.rise_velocity = midpoint_velocity(pair, first, last)[1];
  fit.residual =
      squared_residual(pair, first, last, fit.separation_rate, [&](std::size_t k) { return pair.separation(k); }) +
      squared_residual(pair, first, last, fit.rise_velocity, [&](std::size_t k) { return pair.midpoint(k)[1]; });
  return fit;
}

// The eruption's window and the fields that stay unknown until a pair fills them.
EruptionVortexMatch unmatched(const EruptionEvent& event, std::size_t index, const VortexSeriesExtent& extent,
                              const MatchParameters& parameters) {
  EruptionVortexMatch match;
  match.eruption = index;
  const double bubble_time = event.bubble_diameter / std::max(event.rise_velocity, parameters.minimum_rise_velocity);
  match.window_start = event.eruption_time - parameters.frames_before_eruption * extent.frame_interval;
  match.window_end = event.eruption_time + parameters.window_ratio * bubble_time;
  // Half a frame of slack either side, as for the pairs: frame times carry round-off. A window the
  // frames began inside (a carried run's segment, io/compact_checkpoint.hpp) might have missed a pair
  // born before them, so it is as incomplete as one they ended inside.
  const double slack = 0.5 * extent.frame_interval;
  match.is_window_complete =
      extent.first_frame_time <= match.window_start + slack && extent.last_frame_time >= match.window_end - slack;
  for (double* unknown :
       {&match.delay, &match.axis_offset, &match.height_difference, &match.wall_phase_duration, &match.separation_rate,
        &match.upward_phase_duration, &match.rise_velocity, &match.left_circulation, &match.right_circulation})
    *unknown = nan;
  return match;
}

bool is_in_window(const VortexPairRecord& pair, const EruptionVortexMatch& window, const VortexSeriesExtent& extent) {
  // Half a frame of slack: a pair seen exactly one frame before t_e must not hang on round-off.
  const double slack = 0.5 * extent.frame_interval, first_seen = pair.times.front();
  return first_seen >= window.window_start - slack && first_seen <= window.window_end + slack;
}

// Steps 2-4 of the rule for one pair in the eruption's window; the status says how far it came.
EruptionVortexMatch evaluate(const EruptionEvent& event, const VortexPairRecord& pair, EruptionVortexMatch match,
                             const VortexSeriesExtent& extent, const MatchParameters& parameters) {
  match.pair = pair.id;
  match.delay = pair.times.front() - event.eruption_time;
  match.axis_offset = pair.midpoint(0)[0] - event.apex_x;
  auto height_difference = [&](std::size_t k) { return std::fabs(pair.left_centres[k][1] - pair.right_centres[k][1]); };
  std::size_t n_used = 0;
  while (n_used < pair.n_frames() &&
         height_difference(n_used) <= parameters.max_height_difference_ratio * event.bubble_diameter)
    ++n_used;
  match.n_frames = int(n_used);
  match.height_difference = height_difference(0);
  for (std::size_t k = 0; k < n_used; ++k)
    match.height_difference = std::max(match.height_difference, height_difference(k));
  if (n_used > 0) {
    match.left_circulation = match.right_circulation = 0.0;
    for (std::size_t k = 0; k < n_used; ++k) {
      match.left_circulation += pair.left_circulations[k] / double(n_used);
      match.right_circulation += pair.right_circulations[k] / double(n_used);
    }
  }

  match.status = SignatureStatus::off_axis;
  if (!(std::fabs(match.axis_offset) <= parameters.max_axis_offset_ratio * event.bubble_diameter)) return match;
  match.status = SignatureStatus::not_level;
  if (n_used == 0) return match;
  match.status = SignatureStatus::too_short;
  const std::size_t phase_frames = std::size_t(std::max(parameters.min_phase_frames, 2));
  if (n_used < 2 * phase_frames - 1) return match;

  match.status = SignatureStatus::no_wall_phase;
  const double width = extent.right_wall - extent.left_wall;
  const double wall_band = parameters.wall_band_ratio * width;
  const double lateral_resolution = parameters.min_phase_displacement_cells * extent.cell_size[0];
  const double vertical_resolution = parameters.min_phase_displacement_cells * extent.cell_size[1];
  double best_residual = std::numeric_limits<double>::infinity();
  for (std::size_t split = phase_frames - 1; split + phase_frames <= n_used; ++split) {
    const double wall_duration = pair.times[split] - pair.times.front();
    const double upward_duration = pair.times[n_used - 1] - pair.times[split];
    const PhaseFit towards_walls = fit_phase(pair, 0, split);
    const bool is_near_walls = pair.left_centres[split][0] - extent.left_wall <= wall_band &&
                               extent.right_wall - pair.right_centres[split][0] <= wall_band;
    if (!(towards_walls.separation_rate > 0.0 &&
          std::fabs(towards_walls.rise_velocity) < 0.5 * towards_walls.separation_rate &&
          0.5 * towards_walls.separation_rate * wall_duration >= lateral_resolution && is_near_walls))
      continue;
    match.status = std::max(match.status, SignatureStatus::no_upward_phase);
    const PhaseFit upward = fit_phase(pair, split, n_used - 1);
    if (!(upward.rise_velocity > 0.0 && upward.rise_velocity > 0.5 * std::fabs(upward.separation_rate) &&
          upward.rise_velocity * upward_duration >= vertical_resolution))
      continue;
    const double residual = towards_walls.residual + upward.residual;
    if (residual >= best_residual) continue;
    best_residual = residual;
    match.status = SignatureStatus::toroidal_pair;
    match.wall_phase_duration = wall_duration;
    match.separation_rate = towards_walls.separation_rate;
    match.upward_phase_duration = upward_duration;
    match.rise_velocity = upward.rise_velocity;
  }
  return match;
}

}  // namespace

std::vector<EruptionVortexMatch> match_eruptions_to_vortex_pairs(const std::vector<EruptionEvent>& events,
                                                                 const std::vector<VortexPairRecord>& pairs,
                                                                 const VortexSeriesExtent& extent,
                                                                 const MatchParameters& parameters) {
  std::vector<EruptionVortexMatch> matches;
  std::vector<std::vector<EruptionVortexMatch>> candidates(events.size());
  for (std::size_t e = 0; e < events.size(); ++e) {
    matches.push_back(unmatched(events[e], e, extent, parameters));
    for (const VortexPairRecord& pair : pairs)
      if (!pair.times.empty() && is_in_window(pair, matches[e], extent))
        candidates[e].push_back(evaluate(events[e], pair, matches[e], extent, parameters));
  }
  // Signatures first, closest in time first, each eruption and each pair once.
  std::vector<std::tuple<double, std::size_t, std::size_t>> signatures;
  for (std::size_t e = 0; e < events.size(); ++e)
    for (std::size_t c = 0; c < candidates[e].size(); ++c)
      if (candidates[e][c].has_signature()) signatures.emplace_back(std::fabs(candidates[e][c].delay), e, c);
  std::sort(signatures.begin(), signatures.end());
  std::vector<bool> is_taken(pairs.size(), false), is_matched(events.size(), false);
  auto pair_index = [&](int id) {
    return std::size_t(std::find_if(pairs.begin(), pairs.end(), [&](const VortexPairRecord& p) { return p.id == id; }) -
                       pairs.begin());
  };
  for (const auto& [distance, e, c] : signatures) {
    const std::size_t p = pair_index(candidates[e][c].pair);
    if (is_matched[e] || is_taken[p]) continue;
    is_matched[e] = is_taken[p] = true;
    matches[e] = candidates[e][c];
  }
  // The others: the free pair that came furthest, the earliest of equals.
  for (std::size_t e = 0; e < events.size(); ++e) {
    if (is_matched[e]) continue;
    const EruptionVortexMatch* best = nullptr;
    for (const EruptionVortexMatch& candidate : candidates[e]) {
      if (is_taken[pair_index(candidate.pair)]) continue;
      if (!best || candidate.status > best->status ||
          (candidate.status == best->status && candidate.delay < best->delay))
        best = &candidate;
    }
    if (best) matches[e] = *best;
  }
  return matches;
}

SignatureFrequency signature_frequency(const std::vector<EruptionVortexMatch>& matches) {
  int n_with_signature = 0;
  for (const EruptionVortexMatch& match : matches) n_with_signature += match.has_signature();
  return signature_frequency(n_with_signature, int(matches.size()));
}

SignatureFrequency signature_frequency(int n_with_signature, int n_eruptions) {
  SignatureFrequency frequency;
  frequency.n_eruptions = n_eruptions;
  frequency.n_with_signature = n_with_signature;
  if (n_eruptions == 0) {
    frequency.fraction = nan;
    frequency.interval = {nan, nan};
    return frequency;
  }
  frequency.fraction = double(n_with_signature) / n_eruptions;
  frequency.interval = wilson_interval(n_with_signature, n_eruptions);
  return frequency;
}

}  // namespace freeboard::diagnostics
