// The pocket test of the release-pattern rule (docs/model.md §21): after t_e, is there a compact tracer blob above
// the apex?
//
// A blob is a connected region of cells with c > c_th (connected_regions.hpp); it is a pocket when
//   - its aspect ratio, height over width of its bounding box of cells, lies in [0.5, 2];
//   - its centroid (the mean of its cell centres) lies within |xi| < 0.3, xi = (x - x_0)/w;
//   - its centroid lies at least 0.5 w above the pre-eruption apex y_s(x_0).
// c_th defaults to 0.2 x max(c) in the bubble just before t_e; it is a free parameter because Hartung's
// PLIF threshold is unknown. The numbers come from EruptionSettings.
#pragma once

#include "core/grid_field.hpp"
#include "diagnostics/eruption_settings.hpp"

namespace freeboard::diagnostics {

// The dome a pocket is measured against: the pre-eruption apex and half-width.
struct PocketFrame {
  double apex_x = 0.0;       // x_0 [m]
  double apex_height = 0.0;  // y_s(x_0) before t_e [m]
  double half_width = 0.0;   // w [m]
};

// True when `tracer` (mass fraction at cell centres) holds a pocket above the dome at threshold
// `tracer_threshold` (c_th, absolute); false for c_th <= 0.
bool has_tracer_pocket(const StaggeredGrid& grid, const CellField& tracer, double tracer_threshold,
                       const PocketFrame& dome, const EruptionSettings& settings);

}  // namespace freeboard::diagnostics
