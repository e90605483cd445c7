// EruptionSettings: every threshold of the eruption and release-pattern analysis (docs/model.md §21), with the
// defaults of the release-pattern rule.
//
// Plain data; the case schema ([eruptions], casefile/case_schema.cpp) reads its defaults from a
// default-constructed EruptionSettings, so the schema and the analysis cannot disagree. Lengths along
// the dome are in units of its half-width w (xi = (x - x_0)/w); times of the windows are in units of the
// bubble's rise time d_b/u_b. The thresholds of Step D are proposals to be calibrated against Hartung
// et al. (2008) / Mueller et al. (2009), which is why each one is a key.
#pragma once

namespace freeboard::diagnostics {

struct EruptionSettings {
  // Step A: geometry.
  double void_threshold = 0.8;  // eps_b: a bubble is a connected region with eps > eps_b [-]
  double surface_solids_fraction =
      0.1;                          // y_s: highest y where 1 - eps > this (eps < 1 - this); dome-shell cells too [-]
  double eruption_thickness = 2.0;  // t_e when min delta <= this x d_p [particle diameters]
  int minimum_bubble_cells =
      9;  // a void of fewer cells is not a bubble that erupts: a 3 x 3 block, ~10 d_p in the paper bed [cells]
  double reclosing_time =
      1.0;  // a bubble first seen this soon after an eruption, in its bubble's cells, is that eruption re-closing [d_b/u_b of it]
  // Step B: release profile.
  int sampling_height = 2;              // h_s: the sampling line this many cells above y_s(x) [cells]
  double pre_window = 1.0;              // tau_1 = this x d_b/u_b [rise times]
  double post_window_cap = 3.0;         // tau_2 at most this x d_b/u_b [rise times]
  double release_fraction = 0.95;       // tau_2 ends when this fraction of the window's tracer crossed [-]
  double minimum_rise_velocity = 0.05;  // u_b floor in the rise time, for bubbles seen too briefly [m/s]
  double tracer_threshold = 0.2;        // c_th / max(c) in the bubble just before t_e [-]
  // Step C: features.
  double central_band = 0.33;      // F_c: |xi| <= this; the dome shell's columns too (dome_shell.hpp) [-]
  double side_band_inner = 0.67;   // F_m: up to this; F_s: margins beyond it [-]
  double side_band_outer = 1.5;    // F_s up to this; also the extent of R, A, F_pre [-]
  int entropy_bins = 12;           // N equal xi-bins on [-1, 1] for H
  double smoothing_width = 0.1;    // sigma of the Gaussian smoothing before peak counting [-]
  double peak_threshold = 1.5;     // a peak counts above this x the mean of q on the dome [-]
  double pocket_aspect_min = 0.5;  // pocket: height/width of the blob at least [-]
  double pocket_aspect_max = 2.0;  // ... and at most [-]
  double pocket_offset = 0.3;      // pocket: centroid within |xi| < this [-]
  double pocket_rise = 0.5;        // pocket: centroid at least this x w above the apex [-]
  // Step D: classes.
  double pocket_centroid = 0.25;         // P1: R < this [-]
  double central_centroid = 0.4;         // P2: R < this; P3, P4: R >= this [-]
  double lateral_centroid = 0.6;         // P3: R <= this; P5: R > this [-]
  double pocket_central_fraction = 0.6;  // P1: F_c >= this [-]
  double homogeneous_entropy = 0.9;      // P3: H >= this [-]
  double flank_asymmetry = 0.5;          // P4: |A| >= this [-]
  double apex_peak_offset = 0.3;         // P2: the single peak at |xi| < this [-]
  double side_peak_offset = 0.6;         // P5: both peaks at |xi| >= this [-]
  // Reporting: the bubble regime alpha = u_b / u_i.
  double interstitial_minimum_fluidisation_velocity = 0.0;  // u_i = U_mf/eps_mf; 0 = unknown [m/s]
  friend bool operator==(const EruptionSettings&, const EruptionSettings&) = default;
};

}  // namespace freeboard::diagnostics
