// bubble_log: the rows of bubbles.csv and bed_surface.csv, written the same way by `freeboard run` (on
// the fly) and `freeboard analyse` (from saved snapshots).
//
// bubbles.csv: one row per bubble of a frame: time, track id, cells, area [m^2], equivalent diameter
// [m], centroid x, y, z [m], lowest and highest cell centre [m]. bed_surface.csv: one row per frame:
// time, the number of bubbles, the mean, lowest and highest column surface height y_s [m]. Times with
// 17 digits, so a resumed run can cut a log back to its checkpoint exactly (run/run_log.hpp).
#pragma once

#include <ostream>

#include "diagnostics/bubble_frame.hpp"

namespace freeboard::analyse {

constexpr const char* bubbles_log_header =
    "time_s,track,n_cells,area,equivalent_diameter_m,centroid_x_m,centroid_y_m,centroid_z_m,lowest_m,highest_m\n";
constexpr const char* bed_surface_log_header = "time_s,n_bubbles,mean_height_m,lowest_m,highest_m\n";

// Appends the frame's bubble rows to `bubbles_log` and its surface row to `surface_log`.
void append_bubble_frame(std::ostream& bubbles_log, std::ostream& surface_log, const diagnostics::BubbleFrame& frame);

}  // namespace freeboard::analyse
