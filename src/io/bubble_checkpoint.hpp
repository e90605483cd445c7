// Bubble tracks in checkpoints: /checkpoint/bubbles, so that a resumed run keeps following its bubbles
// with the same track ids.
//
// One row per (track, frame): track (int64), time [s], n_cells (int64), area [m^2 in a slab, m^3 in 3D],
// equivalent_diameter [m], centroid (x 3) [m], lowest, highest [m]; and per track is_open (int64 0/1),
// rows in track order, frames in time order. The layout is in src/io/README.md.
#pragma once

#include <vector>

#include "diagnostics/bubble_tracker.hpp"
#include "io/hdf5_file.hpp"

namespace freeboard::io {

void write_bubble_checkpoint(const Group& checkpoint, const std::vector<diagnostics::BubbleTrack>& tracks);

// Throws IoError when /checkpoint/bubbles is missing or inconsistent.
std::vector<diagnostics::BubbleTrack> read_bubble_checkpoint(const Group& checkpoint);

}  // namespace freeboard::io
