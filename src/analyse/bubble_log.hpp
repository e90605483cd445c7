// bubble_log: the rows of bubbles.csv and bed_surface.csv, written the same way by `freeboard run` (on
// the fly) and `freeboard analyse` (from saved snapshots).
//
// bubbles.csv: one row per bubble of a frame: time, track id, cells, area [m^2], equivalent diameter
// [m], centroid x, y, z [m], lowest and highest cell centre [m]. bed_surface.csv: one row per frame:
// time, the number of bubbles, the mean, lowest and highest column surface height y_s [m]. Times with
// 17 digits, so a resumed run can cut a log back to its checkpoint exactly (run/run_log.hpp). The
// columns are declared once below; headers and rows come from them (io/column_table.hpp).
#pragma once

#include <ostream>

#include "diagnostics/bubble_frame.hpp"
#include "io/column_table.hpp"

namespace freeboard::analyse {

inline constexpr io::LogColumn bubbles_log_columns[] = {{"time_s", io::ColumnKind::time},
                                                        {"track", io::ColumnKind::integer},
                                                        {"n_cells", io::ColumnKind::integer},
                                                        {"area", io::ColumnKind::real},
                                                        {"equivalent_diameter_m", io::ColumnKind::real},
                                                        {"centroid_x_m", io::ColumnKind::real},
                                                        {"centroid_y_m", io::ColumnKind::real},
                                                        {"centroid_z_m", io::ColumnKind::real},
                                                        {"lowest_m", io::ColumnKind::real},
                                                        {"highest_m", io::ColumnKind::real}};

inline constexpr io::LogColumn bed_surface_log_columns[] = {{"time_s", io::ColumnKind::time},
                                                            {"n_bubbles", io::ColumnKind::integer},
                                                            {"mean_height_m", io::ColumnKind::real},
                                                            {"lowest_m", io::ColumnKind::real},
                                                            {"highest_m", io::ColumnKind::real}};

// Appends the frame's bubble rows to `bubbles_log` and its surface row to `surface_log`.
void append_bubble_frame(std::ostream& bubbles_log, std::ostream& surface_log, const diagnostics::BubbleFrame& frame);

}  // namespace freeboard::analyse
