// Greedy one-to-one matching of the objects of a frame (bubbles, vortex cores) to the open tracks:
// candidate pairs are taken cheapest first, each track and each object at most once. Ties in cost
// go to the lower track, then the lower object index, so the result depends on the input alone.
// A matched object continues its track (continue_tracks); one left unmatched starts a track of its
// own (start_track). Deliberately not here: what a
// pair costs, which pairs are candidates and when a track closes (each tracker decides).
#pragma once

#include <algorithm>
#include <cstddef>
#include <tuple>
#include <utility>
#include <vector>

namespace freeboard::diagnostics {

struct GreedyMatching {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (track, object), cheapest first
  std::vector<bool> is_track_matched;
  std::vector<bool> is_object_matched;
};

// Matches from the candidates (cost, track, object) among `n_tracks` tracks and `n_objects` objects.
inline GreedyMatching greedy_matching(std::vector<std::tuple<double, std::size_t, std::size_t>> candidates,
                                      std::size_t n_tracks, std::size_t n_objects) {
  std::sort(candidates.begin(), candidates.end());
  GreedyMatching matching{{}, std::vector<bool>(n_tracks, false), std::vector<bool>(n_objects, false)};
  for (const auto& [cost, track, object] : candidates) {
    if (matching.is_track_matched[track] || matching.is_object_matched[object]) continue;
    matching.is_track_matched[track] = matching.is_object_matched[object] = true;
    matching.pairs.emplace_back(track, object);
  }
  return matching;
}

// Appends each matched object of `objects` to its track at `time` [s]; ids[object] gets the track's id.
template <class Track, class State>
void continue_tracks(std::vector<Track>& tracks, const std::vector<State>& objects, const GreedyMatching& matching,
                     double time, std::vector<int>& ids) {
  for (const auto& [track, object] : matching.pairs) {
    ids[object] = tracks[track].id;
    tracks[track].times.push_back(time);
    tracks[track].states.push_back(objects[object]);
  }
}

// Appends a track (id = its index) seen first at `time` [s] as `state`; returns its id.
template <class Track, class State>
int start_track(std::vector<Track>& tracks, double time, const State& state) {
  Track track;
  track.id = int(tracks.size());
  track.times = {time};
  track.states = {state};
  tracks.push_back(std::move(track));
  return tracks.back().id;
}

}  // namespace freeboard::diagnostics
