// EruptionEvent: one bubble that reached the surface, with its dome, windows, release profile,
// features and class, as EruptionAnalysis (eruption_analysis.hpp) reports it.
#pragma once

#include <array>
#include <string_view>

#include "diagnostics/release_class.hpp"
#include "diagnostics/release_features.hpp"
#include "diagnostics/release_profile.hpp"

namespace freeboard::diagnostics {

// How t_e was found: the bubble joined the region open to the freeboard, or its dome thinned to
// EruptionSettings::eruption_thickness particle diameters while it was still closed.
enum class EruptionCause { connected, thin_dome };
inline constexpr std::array<std::string_view, 2> eruption_cause_names = {"connected", "thin-dome"};
constexpr std::string_view name(EruptionCause cause) { return eruption_cause_names[static_cast<int>(cause)]; }

// Where the apex velocity at peak release came from: the dome shell's particles (dome_shell.hpp), the
// surface's particles in the shell's columns once the shell has dispersed, or, for a frame without
// particle velocities, dy_s/dt at the apex column; none without a release (no peak).
enum class ApexVelocitySource { dome_particles, surface_particles, surface_rate, none };
inline constexpr std::array<std::string_view, 4> apex_velocity_source_names = {"dome-particles", "surface-particles",
                                                                               "surface-rate", "none"};
constexpr std::string_view name(ApexVelocitySource source) {
  return apex_velocity_source_names[static_cast<int>(source)];
}

struct EruptionEvent {
  int track_id = 0;            // the bubble's track (bubble_tracker.hpp)
  double eruption_time = 0.0;  // t_e [s]
  EruptionCause cause = EruptionCause::connected;
  // The dome of the last frame in which the bubble was closed (at t_e itself for a thin dome).
  double apex_x = 0.0;             // x_0 [m]
  double apex_height = 0.0;        // y_s(x_0) [m]
  double half_width = 0.0;         // w [m]
  double minimum_thickness = 0.0;  // min delta [m]
  // The bubble's track up to t_e.
  double bubble_diameter = 0.0;  // d_b, the mean equivalent diameter [m]
  double rise_velocity = 0.0;    // u_b, the track's fitted slope [m/s]
  int track_frames = 0;          // frames the track was seen in, up to t_e (its slope's points)
  // The window [t_e - tau_1, t_e + tau_2] and the release in it.
  double pre_window = 0.0;         // tau_1 [s]
  double post_window = 0.0;        // tau_2 [s]
  bool is_window_complete = true;  // false when the frames ended before t_e + tau_2's cap or began after t_e - tau_1
  double tracer_threshold = 0.0;   // c_th of the pocket test [-]
  double peak_release_time = 0.0;  // the frame of the largest release rate [s]
  ApexVelocitySource apex_velocity_source = ApexVelocitySource::none;  // of features.apex_velocity_at_peak_release
  ReleaseProfile profile;
  ReleaseFeatures features;
  ReleaseClass release_class = ReleaseClass::no_release;
};

}  // namespace freeboard::diagnostics
